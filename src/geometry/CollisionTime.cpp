// Copyright (c) 2026 the beadpack authors
// SPDX-License-Identifier: MIT
//
// Sphere–wall contact times of growing spheres (see CollisionTime.hpp for the papers).
#include "geometry/CollisionTime.hpp"

namespace beadpack {

double plane_collision_time(double gap0, double w, double h) {
  // The gap closes at w + h: the centre approaches at w and the surface grows toward the
  // plane at h. A sphere touching the plane after a wall collision closes at < 0: no root.
  const double closing = w + h;
  if (!(closing > 0.0)) return no_collision;
  if (gap0 <= 0.0) return 0.0;
  return gap0 / closing;
}

double cylinder_wall_time(const Vec3& centre, const Vec3& velocity, double radius, double r0,
                          double h) {
  return inner_collision_time(Vec3(centre.x(), centre.y(), 0.0),
                              Vec3(velocity.x(), velocity.y(), 0.0), radius - r0, h);
}

}  // namespace beadpack
