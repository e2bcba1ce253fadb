// Copyright (c) 2026 the beadpack authors
// SPDX-License-Identifier: MIT
#pragma once

// The drop-and-roll engine: Visscher & Bolsterli, Nature 239 (1972) 504, doi:10.1038/239504a0,
// with the refinements of Jodrey & Tory, Simulation 32 (1979) 1, doi:10.1177/003754977903200102.

#include <array>
#include <cmath>
#include <cstdint>
#include <limits>
#include <vector>

#include "core/Container.hpp"
#include "core/Rng.hpp"
#include "core/Vec3.hpp"
#include "geometry/RestPosition.hpp"
#include "neighbors/CellGrid.hpp"
#include "neighbors/RandomPlacement.hpp"

namespace beadpack {

/// What holds a sphere: a placed sphere (its index), the base, or a wall (box walls 0..3 are
/// x = 0, x = lx, y = 0, y = ly; 4 is the cylinder wall).
struct Support {
  enum class Kind : std::uint8_t { Sphere, Base, Wall };
  Kind kind = Kind::Sphere;
  std::uint32_t index = 0;
  bool operator==(const Support&) const = default;
};

/// Where one dropped sphere came to rest.
struct DropResult {
  Vec3 centre = Vec3::Zero();         ///< m, in the primary cell of periodic axes
  std::array<Support, 8> supports{};  ///< every object it touches at rest
  int support_count = 0;
  int rolls = 0;  ///< path segments (fall, roll, groove) it went through
};

/// Places spheres one at a time: each falls vertically from above the local top, rolls over
/// the first sphere it meets, then along the groove of two supports, until three supports
/// (spheres, the base, the wall) hold it — its weight lies in the cone of their contact
/// normals, i.e. its centre projects inside their triangle — or it touches the base. Every
/// segment of the path is a circle, a vertical line or (sphere against the cylinder wall) a
/// curve on the cylinder, and each contact along it is solved exactly (geometry/RestPosition).
/// Supports are found through the shared CellGrid, so a drop costs O(1): O(N) for a packing.
class Depositor {
 public:
  /// `r_min`, `r_max`: the range of radii to come (m); `bed_height`: a guess of the final bed
  /// height (m; sizes the grid); `max_rolls`: segments before a drop is an error.
  Depositor(const Container& container, double r_min, double r_max, double bed_height,
            int max_rolls);

  /// Adds a sphere where it is, without dropping it (fixtures, tests).
  void add(const Vec3& centre, double radius);
  /// Drops a sphere of radius `radius` (m) from above (x, y); does not add it. RunError when
  /// it has not come to rest after `max_rolls` segments.
  DropResult drop(double x, double y, double radius);
  /// A uniformly random (x, y) where a sphere of this radius fits inside the vessel.
  std::array<double, 2> random_start(Rng& rng, double radius) const;

  std::size_t size() const { return m_x.size(); }
  const std::vector<Vec3>& centres() const { return m_x; }
  const std::vector<double>& radii() const { return m_r; }
  const Domain& domain() const { return m_grid.domain(); }

 private:
  /// A support the moving sphere can touch, as a surface for its centre.
  struct Object {
    enum class Kind : std::uint8_t { Sphere, Plane, Cylinder };
    Kind kind = Kind::Sphere;
    Support tag;
    Vec3 c = Vec3::Zero();  ///< sphere: centre (the image near the path); plane: unit normal
    double R = 0.0;         ///< sphere: contact distance r + r_k; plane: offset; cylinder: W

    CentreSphere sphere() const { return {c, R}; }
    CentrePlane plane() const { return {c, R}; }
    Vec3 normal(const Vec3& p) const {
      switch (kind) {
        case Kind::Sphere:
          return (p - c).normalized();
        case Kind::Plane:
          return c;
        case Kind::Cylinder: {
          const double h = std::sqrt(p.x() * p.x() + p.y() * p.y());
          return h > 0.0 ? Vec3(-p.x() / h, -p.y() / h, 0.0) : Vec3::UnitX();
        }
      }
      return Vec3::UnitZ();
    }
    double gap(const Vec3& p) const {
      switch (kind) {
        case Kind::Sphere:
          return (p - c).norm() - R;
        case Kind::Plane:
          return c.dot(p) - R;
        case Kind::Cylinder:
          return R - std::sqrt(p.x() * p.x() + p.y() * p.y());
      }
      return std::numeric_limits<double>::infinity();
    }
  };
  struct Path;
  struct Motion;

  void set_walls(double radius);
  void gather(const Vec3& centre, double reach, double radius);
  void fall(Vec3& p, double radius);
  void contacts_at(const Vec3& p);
  Motion choose(const Vec3& p) const;
  Path make_path(const Motion& motion, const Vec3& p) const;
  double first_event(const Path& path, const Motion& motion, double radius, double s_hi,
                     Support& hit, bool& has_hit) const;
  void polish(Vec3& p) const;
  double local_top(double x, double y, double reach) const;
  std::size_t column_of(int i, int j) const;

  Container m_container;
  CellGrid m_grid;
  PlacementRegion m_start_region;  // where random_start draws
  Vec3 m_inverse_length;           // 1/L of the grid's domain, for its minimum images
  int m_max_rolls;
  double m_r_max;
  std::vector<Vec3> m_x;
  std::vector<double> m_r;
  std::vector<std::array<double, 4>>
      m_xr;  // centre and radius together: one cache line per candidate

  // Highest top (z + r) of the spheres whose centre lies in each column: where a fall starts.
  double m_column_edge[2] = {1.0, 1.0};
  int m_columns[2] = {1, 1};
  std::vector<double> m_top;

  // Scratch of the current drop (no allocation once warmed up).
  std::vector<Object> m_walls;
  std::vector<Object> m_candidates;
  std::vector<Object> m_contacts;
  double m_W = 0.0;  // centre cylinder radius of the current drop, m
};

}  // namespace beadpack
