// Copyright (c) 2026 the beadpack authors
// SPDX-License-Identifier: MIT
#pragma once

#include <array>

#include "core/Vec3.hpp"

namespace beadpack {

/// The vessel, in LIGGGHTS/LAMMPS script coordinates: a cylinder has its axis along z through
/// x = y = 0 and its base at z = 0; a box spans [0, lx] × [0, ly] × [0, lz]. A box side may be
/// periodic; a cylinder is closed at the base and open at the top (height bounds insertion).
struct Container {
  enum class Shape { Cylinder, Box };

  Shape shape = Shape::Cylinder;
  double diameter = 0.0;                              ///< cylinder inner diameter, m
  double height = 0.0;                                ///< cylinder: top of the insertion region, m
  Vec3 size = Vec3::Zero();                           ///< box: lx, ly, lz, m
  std::array<bool, 3> periodic{false, false, false};  ///< box: periodic along x, y, z

  static Container cylinder(double diameter, double height);
  static Container box(const Vec3& size, std::array<bool, 3> periodic = {false, false, false});

  bool is_cylinder() const { return shape == Shape::Cylinder; }
  double radius() const { return 0.5 * diameter; }  ///< cylinder, m
  /// Top of the container along z, m.
  double top() const { return is_cylinder() ? height : size.z(); }
  /// Axis-aligned bounds of the container, m.
  Vec3 lower() const;
  Vec3 upper() const;
  /// Volume of the container between z = 0 and z = `z_top`, m³ (whole height of a box's
  /// cross-section; `z_top` is not clamped).
  double volume_below(double z_top) const;
  /// Total volume, m³.
  double volume() const { return volume_below(top()); }
  /// Cross-section area in a horizontal plane, m².
  double cross_section() const;
  /// Smallest lateral extent: the diameter, or min(lx, ly) of a box, m.
  double lateral_extent() const;
  /// How far the sphere (centre, radius) pokes through a wall, m (≤ 0 when clear). Periodic
  /// sides and the open top of a cylinder are not walls.
  double wall_overlap(const Vec3& centre, double radius) const;
  /// The centre lies inside (on periodic axes: inside the primary cell).
  bool contains(const Vec3& centre) const;

  bool operator==(const Container&) const = default;
};

}  // namespace beadpack
