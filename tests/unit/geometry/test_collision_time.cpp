// Copyright (c) 2026 the beadpack authors
// SPDX-License-Identifier: MIT
//
// Contact times of moving, growing spheres against hand-solved geometries.
#include <catch2/catch.hpp>
#include <cmath>

#include "geometry/CollisionTime.hpp"
#include "support/Tolerances.hpp"

using namespace beadpack;
using Catch::Matchers::WithinAbs;
using Catch::Matchers::WithinRel;

TEST_CASE("pair collision times of non-growing spheres", "[geometry][collision]") {
  SECTION("head-on: the gap over the closing speed") {
    // Centres 3 apart, contact at 1, closing at 1: t = 2.
    REQUIRE_THAT(pair_collision_time(Vec3(3, 0, 0), Vec3(-1, 0, 0), 1.0, 0.0),
                 WithinRel(2.0, tol::round_off));
  }
  SECTION("oblique: impact parameter b < sigma") {
    // j at (x0, b) moving at −u along x: touches when x = √(σ² − b²).
    const double x0 = 5.0, b = 0.6, u = 2.0, sigma = 1.0;
    const double expected = (x0 - std::sqrt(sigma * sigma - b * b)) / u;
    REQUIRE_THAT(pair_collision_time(Vec3(x0, b, 0), Vec3(-u, 0, 0), sigma, 0.0),
                 WithinRel(expected, tol::round_off));
  }
  SECTION("a miss and a receding pair never touch") {
    REQUIRE(pair_collision_time(Vec3(5, 1.2, 0), Vec3(-1, 0, 0), 1.0, 0.0) == no_collision);
    REQUIRE(pair_collision_time(Vec3(2, 0, 0), Vec3(1, 0, 0), 1.0, 0.0) == no_collision);
    REQUIRE(pair_collision_time(Vec3(2, 0, 0), Vec3::Zero(), 1.0, 0.0) == no_collision);
  }
  SECTION("a gap of 1e-14 keeps full relative precision (no cancellation)") {
    // The textbook root (−b − √(b² − ac))/a loses every digit here; the stable form keeps them.
    const double gap = 1e-14;
    const double t = pair_collision_time(Vec3(1.0 + gap, 0, 0), Vec3(-1, 0.3, 0), 1.0, 0.0);
    // |r + vt|² = 1 with r = 1+ε, v = (−1, 0.3): t ≈ ε/1 to first order; the relative error
    // of the representation of 1+ε (1e-16/1e-14) bounds the agreement to ~1e-2.
    REQUIRE_THAT(t, WithinRel(gap, 2e-2));
    REQUIRE(t > 0.0);
  }
}

TEST_CASE("pair collision times of growing spheres", "[geometry][collision]") {
  SECTION("head-on, growing: the gap closes at u + g") {
    // |r| − u t = σ0 + g t  →  t = (|r| − σ0)/(u + g) = (4 − 1)/(1 + 0.5) = 2.
    REQUIRE_THAT(pair_collision_time(Vec3(0, 0, 4), Vec3(0, 0, -1), 1.0, 0.5),
                 WithinRel(2.0, tol::round_off));
  }
  SECTION("at rest, growing: the gap over the growth rate") {
    REQUIRE_THAT(pair_collision_time(Vec3(1.5, 0, 0), Vec3::Zero(), 1.0, 0.25),
                 WithinRel(2.0, tol::round_off));
  }
  SECTION("receding slower than the growth still collides") {
    // |r| + 0.5 t = 1 + t → t = (2 − 1)/0.5 = 2.
    REQUIRE_THAT(pair_collision_time(Vec3(2, 0, 0), Vec3(0.5, 0, 0), 1.0, 1.0),
                 WithinRel(2.0, tol::round_off));
  }
  SECTION("oblique, growing: built to touch at t = 2") {
    // σ(t) = 1 + 0.5 t = 2 at t = 2; b = 1.2 and x(2) = √(4 − 1.44) = 1.6 with u = 1 give x0 = 3.6.
    // (3.6 − t)² + 1.44 = (1 + 0.5 t)² has roots 2 and 8.93: the first is returned.
    REQUIRE_THAT(pair_collision_time(Vec3(3.6, 1.2, 0), Vec3(-1, 0, 0), 1.0, 0.5),
                 WithinRel(2.0, tol::round_off));
  }
  SECTION("overlap by round-off while closing: collide now") {
    REQUIRE(pair_collision_time(Vec3(1.0 - 1e-15, 0, 0), Vec3(-0.1, 0, 0), 1.0, 0.0) == 0.0);
  }
  SECTION("touching: opening faster than the growth never meets again, slower collides now") {
    // Opening at 1 along r (transverse 2) with growth 0.5: b = 1 − 0.5 > 0 and |v| > g: never.
    REQUIRE(pair_collision_time(Vec3(1, 0, 0), Vec3(1, 2, 0), 1.0, 0.5) == no_collision);
    // Opening at 0.6 with growth 1: in the frame of the surfaces they close: collide now.
    REQUIRE(pair_collision_time(Vec3(1, 0, 0), Vec3(0.6, 0, 0), 1.0, 1.0) == 0.0);
  }
}

TEST_CASE("a growing sphere meets a plane", "[geometry][collision]") {
  // Centre 2 above the plane, radius 0.5, falling at 1, growing at 0.25: 2 − t = 0.5 + 0.25 t.
  REQUIRE_THAT(plane_collision_time(2.0 - 0.5, 1.0, 0.25), WithinRel(1.2, tol::round_off));
  // Moving away faster than it grows: never; moving away slower: it still meets the plane.
  REQUIRE(plane_collision_time(1.5, -0.5, 0.25) == no_collision);
  REQUIRE_THAT(plane_collision_time(1.5, -0.25, 0.75), WithinRel(3.0, tol::round_off));
  // Touching after a wall collision and moving away: never.
  REQUIRE(plane_collision_time(0.0, -1.25, 0.25) == no_collision);
}

TEST_CASE("a growing sphere meets the cylinder wall (2-D root)", "[geometry][collision]") {
  const double radius = 5.0;
  SECTION("radial, not growing") {
    // ρ = 1, r0 = 1, u = 1 outward: 1 + t = 5 − 1.
    REQUIRE_THAT(cylinder_wall_time(Vec3(1, 0, 3), Vec3(1, 0, 7), radius, 1.0, 0.0),
                 WithinRel(3.0, tol::round_off));
  }
  SECTION("radial, growing") {
    const double h = 0.5;
    REQUIRE_THAT(cylinder_wall_time(Vec3(1, 0, 0), Vec3(1, 0, 0), radius, 1.0, h),
                 WithinRel(3.0 / (1.0 + h), tol::round_off));
  }
  SECTION("chordal, not growing: |(t, 2)| = 4") {
    REQUIRE_THAT(cylinder_wall_time(Vec3(0, 2, 0), Vec3(1, 0, -3), radius, 1.0, 0.0),
                 WithinRel(std::sqrt(12.0), tol::round_off));
  }
  SECTION("chordal, growing with |u| = h (the quadratic degenerates to linear)") {
    // √(t² + 4) = 4 − t  →  8t = 12.
    REQUIRE_THAT(cylinder_wall_time(Vec3(0, 2, 0), Vec3(1, 0, 0), radius, 1.0, 1.0),
                 WithinRel(1.5, tol::round_off));
  }
  SECTION("chordal, growing") {
    // √(t² + 4) = 4 − 0.5 t  →  0.75 t² + 4 t − 12 = 0.
    const double expected = (-4.0 + std::sqrt(16.0 + 36.0)) / 1.5;
    REQUIRE_THAT(cylinder_wall_time(Vec3(0, 2, 0), Vec3(1, 0, 0), radius, 1.0, 0.5),
                 WithinRel(expected, tol::round_off));
  }
  SECTION("at rest, growing: the gap over the growth rate") {
    REQUIRE_THAT(cylinder_wall_time(Vec3(0, 2, 0), Vec3::Zero(), radius, 1.0, 0.5),
                 WithinRel(4.0, tol::round_off));
  }
  SECTION("touching after a wall collision, moving inward: the far side, not now") {
    // ρ = 4 = R − r0, moving inward at 1 along −x: meets the far side at ρ = −4, t = 8.
    REQUIRE_THAT(cylinder_wall_time(Vec3(4, 0, 0), Vec3(-1, 0, 0), radius, 1.0, 0.0),
                 WithinRel(8.0, tol::round_off));
  }
}

TEST_CASE("inner collision time in 3-D (a sphere leaving its neighborhood)",
          "[geometry][collision]") {
  // Sphere at the centre of a ball: leaves when |v| t = rho0 − h t.
  REQUIRE_THAT(inner_collision_time(Vec3::Zero(), Vec3(0.6, 0, 0.8), 2.0, 0.5),
               WithinRel(2.0 / 1.5, tol::round_off));
  // Off centre, diagonal: |(1,0,0) + (0,1,1)·t/√2| = 3 → 1 + t²= 9.
  REQUIRE_THAT(inner_collision_time(Vec3(1, 0, 0), Vec3(0, 1, 1) / std::sqrt(2.0), 3.0, 0.0),
               WithinRel(std::sqrt(8.0), tol::round_off));
  // Already past the boundary while moving out: now.
  REQUIRE(inner_collision_time(Vec3(2.0, 0, 0), Vec3(1, 0, 0), 2.0, 0.0) == 0.0);
  REQUIRE_THAT(inner_collision_time(Vec3::Zero(), Vec3::Zero(), 1.0, 0.25),
               WithinAbs(4.0, tol::round_off));
}
