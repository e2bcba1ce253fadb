// Copyright (c) 2026 the beadpack authors
// SPDX-License-Identifier: MIT
#pragma once

// Exact areas of a disc cut by a disc or a rectangle, and volumes of a sphere cut by a slab,
// a coaxial cylinder and an axis-aligned box. Slab volumes are the closed-form cap formula.
// A sphere that crosses the side of a cylinder (or two faces of a box) is integrated along z
// over its exact horizontal slices: the integrand is split at every height where a slice
// becomes tangent to a boundary line or passes a corner, and each piece is integrated by
// Gauss–Legendre after a smoothstep substitution that removes the (z − z_k)^{3/2} behaviour
// at those heights; the result agrees with the elliptic-integral closed form (Lamarche &
// Leroy, Comput. Phys. Commun. 59 (1990) 359, doi:10.1016/0010-4655(90)90184-3) to round-off
// (to ≈ 1e-11 relative against a converged independent integration).

#include <limits>

#include "core/Vec3.hpp"

namespace beadpack {

/// +∞, for open sides of slabs and boxes.
inline constexpr double unbounded = std::numeric_limits<double>::infinity();

/// Area of the part of a disc of radius `s` (m) that lies inside a disc of radius `big_r` (m)
/// whose centre is `distance` (m) away, m².
double disc_disc_area(double s, double big_r, double distance);

/// Area of the disc of centre (cx, cy) and radius `s` inside the rectangle [x0, x1] × [y0, y1]
/// (m; bounds may be ±`unbounded`), m².
double disc_rect_area(double cx, double cy, double s, double x0, double x1, double y0, double y1);

/// Volume of a sphere of radius `r` with centre height `zc` between the planes z0 ≤ z ≤ z1
/// (m; bounds may be ±`unbounded`), m³. Closed form (spherical caps).
double sphere_slab_volume(double zc, double r, double z0, double z1);

/// Volume of the sphere (centre `c`, radius `r`) inside the cylinder of radius `big_r` about
/// the z axis, between z0 ≤ z ≤ z1 (m), m³.
double sphere_cylinder_volume(const Vec3& c, double r, double big_r, double z0, double z1);

/// Volume of the sphere (centre `c`, radius `r`) inside the box [lo, hi] (m; components may
/// be ±`unbounded`), m³.
double sphere_box_volume(const Vec3& c, double r, const Vec3& lo, const Vec3& hi);

}  // namespace beadpack
