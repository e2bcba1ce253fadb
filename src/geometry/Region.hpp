// Copyright (c) 2026 the beadpack authors
// SPDX-License-Identifier: MIT
#pragma once

#include <array>

#include "core/Container.hpp"
#include "core/Vec3.hpp"

namespace beadpack {

/// A measuring volume: an upright cylinder about the z axis (radius, z range) or an
/// axis-aligned box. A box axis marked `open` is periodic and measured over its whole period:
/// a sphere counts wholly along it (its periodic images make up what pokes out).
struct Region {
  enum class Shape { Cylinder, Box };
  Shape shape = Shape::Cylinder;
  double radius = 0.0;                            ///< cylinder, m
  Vec3 lower = Vec3::Zero();                      ///< box corner (cylinder: only z is used), m
  Vec3 upper = Vec3::Zero();                      ///< m
  std::array<bool, 3> open{false, false, false};  ///< box: periodic axis, whole period

  static Region cylinder(double radius, double z0, double z1);
  static Region box(const Vec3& lower, const Vec3& upper, std::array<bool, 3> open = {});

  /// The centre lies inside (open axes always count as inside).
  bool contains(const Vec3& x) const;
  /// Volume, m³.
  double volume() const;
  /// Exact volume of the sphere (centre, radius) inside the region, m³.
  double sphere_volume(const Vec3& centre, double radius) const;
  /// Exact area of the horizontal slice disc (centre (x, y), radius s) inside the region's
  /// cross-section, m² (the z range is not applied).
  double slice_area(double x, double y, double s) const;
  /// Cross-section area, m².
  double cross_section() const;
  bool empty() const;
};

/// The whole container up to height `z_top` as a region (a box's periodic axes are open).
Region container_region(const Container& container, double z_top);

}  // namespace beadpack
