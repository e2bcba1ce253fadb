// Copyright (c) 2026 the beadpack authors
// SPDX-License-Identifier: MIT
#pragma once

// Contact times of moving, growing spheres: the exact roots of the contact quadratics of
// event-driven hard-sphere dynamics with growing radii (Lubachevsky & Stillinger 1990,
// J. Stat. Phys. 60:561, doi:10.1007/BF01025983; Donev, Torquato & Stillinger 2005,
// J. Comput. Phys. 202:737, doi:10.1016/j.jcp.2004.08.014). Every root is taken in the
// cancellation-free form c / (−b + √(b² − ac)) or (−b + √(b² − ac)) / a, whichever adds two
// numbers of the same sign (Press et al., Numerical Recipes, §5.6), so that a pair a hair
// apart gets its time to full relative precision.
//
// Units are whatever the caller uses (the ls packer: mean nominal diameters and the thermal
// speed); the functions only need consistent ones. The hot ones are inline: the ls event
// loop calls them tens of times per collision.

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdint>
#include <limits>

#include "core/Vec3.hpp"

namespace beadpack {

/// The time returned when no contact lies ahead.
inline constexpr double no_collision = std::numeric_limits<double>::infinity();

/// `condition ? yes : no` by bit masks, so the compiler cannot turn it into a branch.
inline double select_value(bool condition, double yes, double no) {
  const std::uint64_t mask = std::uint64_t{0} - static_cast<std::uint64_t>(condition);
  return std::bit_cast<double>((std::bit_cast<std::uint64_t>(yes) & mask) |
                               (std::bit_cast<std::uint64_t>(no) & ~mask));
}

/// Time until two spheres touch: `r` is centre j minus centre i, `v` velocity j minus i,
/// `sigma0` the contact distance now (sum of the radii), `g` its growth rate dσ/dt (≥ 0).
/// Solves |r + v t| = sigma0 + g t for the first t ≥ 0; `no_collision` when they never touch.
/// Overlapping (round-off) and still closing in the frame of the growing surfaces: 0, so the
/// caller pushes them apart at once; overlapping but opening: the time they close again, or 0
/// when they would never clear (the caller's collision rule then opens them faster).
inline double pair_collision_time(const Vec3& r, const Vec3& v, double sigma0, double g) {
  // f(t) = a t² + 2 b t + c with b half the rate of change of |r|² − σ² at t = 0. The roots
  // in the stable form: q = −(b + sign(b)·√(b² − ac)), t = c/q (the smaller root when b < 0)
  // or q/a (the larger when b ≥ 0). Written as selects rather than branches: the sign of b is
  // a coin toss in a dense fluid, and a mispredicted branch costs more than the arithmetic.
  const double b = r.dot(v) - sigma0 * g;
  const double a = v.squaredNorm() - g * g;
  const double c = r.squaredNorm() - sigma0 * sigma0;
  const double disc = b * b - a * c;
  const double root = std::sqrt(std::max(disc, 0.0));
  const bool closing = b < 0.0;
  const double q = select_value(closing, root - b, -(b + root));
  const double t = select_value(closing, c, q) / select_value(closing, q, a);
  // Closing: a contact unless a miss (disc < 0) of spheres apart (c > 0); overlapping
  // (c ≤ 0) gives t ≤ 0, clamped to 0: collide now. Receding in the frame of the surfaces:
  // only a growth faster than the relative speed (a < 0) brings them back, and when they
  // overlap and would never clear (disc < 0), at once.
  const bool hit = closing ? (disc >= 0.0) | (c <= 0.0) : (a < 0.0);
  const double when = select_value(!closing & (disc < 0.0), 0.0, std::max(t, 0.0));
  return select_value(hit, when, no_collision);
}

/// Time until a growing sphere inside a fixed sphere reaches it; with `d` and `v` in a plane
/// (z = 0) the same for a cylinder around the z axis. `d`: the sphere's centre relative to the
/// container's centre (axis), `v` its velocity, `rho0` the container radius minus the sphere's
/// radius now, `h` the sphere's growth rate dr/dt (≥ 0). Solves |d + v t| = rho0 − h t for the
/// first t ≥ 0. Touching (round-off) and moving outward faster than −h: 0.
inline double inner_collision_time(const Vec3& d, const Vec3& v, double rho0, double h) {
  const double a = v.squaredNorm() - h * h;
  const double b = d.dot(v) + rho0 * h;  // > 0: the gap to the wall is closing
  const double c = d.squaredNorm() - rho0 * rho0;
  double disc = b * b - a * c;
  if (disc < 0.0) disc = 0.0;  // round-off only: inside (c ≤ 0) a root always exists
  if (b >= 0.0) {
    if (c >= 0.0) return 0.0;
    return -c / (b + std::sqrt(disc));  // both terms positive
  }
  // Moving inward faster than the growth: |v| > h, so a > 0, and the wall is met at the
  // larger root (also when c is a round-off above 0 right after a wall collision).
  if (a <= 0.0) return 0.0;
  return (-b + std::sqrt(disc)) / a;
}

/// Time until a growing sphere meets a plane: `gap0` is the distance from the centre to the
/// plane minus the radius now, `w` the velocity component toward the plane, `h` dr/dt.
double plane_collision_time(double gap0, double w, double h);

/// Time until a growing sphere inside a cylinder of radius `radius` around the z axis meets
/// the curved wall: `centre`, `velocity` of the sphere (their z parts are ignored), `r0` its
/// radius now, `h` dr/dt. The 2-D root of |ρ + u t| = radius − r0 − h t.
double cylinder_wall_time(const Vec3& centre, const Vec3& velocity, double radius, double r0,
                          double h);

}  // namespace beadpack
