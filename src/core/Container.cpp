// Copyright (c) 2026 the beadpack authors
// SPDX-License-Identifier: MIT
#include "core/Container.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace beadpack {

Container Container::cylinder(double diameter, double height) {
  Container c;
  c.shape = Shape::Cylinder;
  c.diameter = diameter;
  c.height = height;
  return c;
}

Container Container::box(const Vec3& size, std::array<bool, 3> periodic) {
  Container c;
  c.shape = Shape::Box;
  c.size = size;
  c.periodic = periodic;
  return c;
}

Vec3 Container::lower() const {
  return is_cylinder() ? Vec3(-radius(), -radius(), 0.0) : Vec3::Zero();
}

Vec3 Container::upper() const { return is_cylinder() ? Vec3(radius(), radius(), height) : size; }

double Container::cross_section() const {
  return is_cylinder() ? std::numbers::pi * radius() * radius() : size.x() * size.y();
}

double Container::volume_below(double z_top) const { return cross_section() * z_top; }

double Container::lateral_extent() const {
  return is_cylinder() ? diameter : std::min(size.x(), size.y());
}

double Container::wall_overlap(const Vec3& centre, double r) const {
  double worst = -r;  // clear by a radius means no overlap
  if (is_cylinder()) {
    const double rho = std::hypot(centre.x(), centre.y());
    worst = std::max(worst, rho + r - radius());
    worst = std::max(worst, r - centre.z());
    return worst;
  }
  for (int axis = 0; axis < 3; ++axis) {
    if (periodic[static_cast<std::size_t>(axis)]) continue;
    worst = std::max(worst, r - centre[axis]);
    worst = std::max(worst, centre[axis] + r - size[axis]);
  }
  return worst;
}

bool Container::contains(const Vec3& centre) const {
  if (is_cylinder()) {
    return std::hypot(centre.x(), centre.y()) <= radius() && centre.z() >= 0.0;
  }
  for (int axis = 0; axis < 3; ++axis) {
    if (centre[axis] < 0.0 || centre[axis] > size[axis]) return false;
  }
  return true;
}

}  // namespace beadpack
