// Copyright (c) 2026 the beadpack authors
// SPDX-License-Identifier: MIT
#include "geometry/Region.hpp"

#include <cmath>
#include <numbers>

#include "geometry/SphereVolumes.hpp"

namespace beadpack {

Region Region::cylinder(double radius, double z0, double z1) {
  Region g;
  g.shape = Shape::Cylinder;
  g.radius = radius;
  g.lower = Vec3(-radius, -radius, z0);
  g.upper = Vec3(radius, radius, z1);
  return g;
}

Region Region::box(const Vec3& lower, const Vec3& upper, std::array<bool, 3> open) {
  Region g;
  g.shape = Shape::Box;
  g.lower = lower;
  g.upper = upper;
  g.open = open;
  return g;
}

bool Region::contains(const Vec3& x) const {
  if (shape == Shape::Cylinder) {
    return x.x() * x.x() + x.y() * x.y() <= radius * radius && x.z() >= lower.z() &&
           x.z() <= upper.z();
  }
  for (int a = 0; a < 3; ++a) {
    if (open[static_cast<std::size_t>(a)]) continue;
    if (x[a] < lower[a] || x[a] > upper[a]) return false;
  }
  return true;
}

double Region::cross_section() const {
  if (shape == Shape::Cylinder) return std::numbers::pi * radius * radius;
  return (upper.x() - lower.x()) * (upper.y() - lower.y());
}

double Region::volume() const { return empty() ? 0.0 : cross_section() * (upper.z() - lower.z()); }

bool Region::empty() const {
  if (shape == Shape::Cylinder) return !(radius > 0.0) || !(upper.z() > lower.z());
  return !(upper.x() > lower.x() && upper.y() > lower.y() && upper.z() > lower.z());
}

namespace {
Vec3 bound(const Region& g, const Vec3& v, double sign) {
  Vec3 b = v;
  for (int a = 0; a < 3; ++a)
    if (g.open[static_cast<std::size_t>(a)]) b[a] = sign * unbounded;
  return b;
}
}  // namespace

double Region::sphere_volume(const Vec3& centre, double r) const {
  if (shape == Shape::Cylinder)
    return sphere_cylinder_volume(centre, r, radius, lower.z(), upper.z());
  return sphere_box_volume(centre, r, bound(*this, lower, -1.0), bound(*this, upper, 1.0));
}

double Region::slice_area(double x, double y, double s) const {
  if (shape == Shape::Cylinder) return disc_disc_area(s, radius, std::hypot(x, y));
  const Vec3 lo = bound(*this, lower, -1.0);
  const Vec3 hi = bound(*this, upper, 1.0);
  return disc_rect_area(x, y, s, lo.x(), hi.x(), lo.y(), hi.y());
}

Region container_region(const Container& container, double z_top) {
  if (container.is_cylinder()) return Region::cylinder(container.radius(), 0.0, z_top);
  Vec3 upper = container.size;
  upper.z() = container.periodic[2] ? container.size.z() : z_top;
  return Region::box(Vec3::Zero(), upper, container.periodic);
}

}  // namespace beadpack
