// Copyright (c) 2026 the beadpack authors
// SPDX-License-Identifier: MIT
#include <catch2/catch.hpp>
#include <cmath>

#include "geometry/Window.hpp"
#include "support/Tolerances.hpp"

using namespace beadpack;
using Catch::Matchers::WithinAbs;
using Catch::Matchers::WithinRel;

TEST_CASE("window of two touching equal spheres: sqrt(2 R rc + rc^2) - rc", "[geometry]") {
  // The paper's Fig. 14 model; R = 1.125 mm beads, rc = 15 µm.
  for (double big_r : {1.125e-3, 0.375e-3, 1.0}) {
    for (double rc : {15e-6, 1e-3, 0.2}) {
      const double expect = std::sqrt(2 * big_r * rc + rc * rc) - rc;
      REQUIRE_THAT(window_radius(big_r, big_r, 2 * big_r, rc), WithinRel(expect, tol::geometry));
    }
  }
}

TEST_CASE("window of unequal and gapped spheres from the triangle construction", "[geometry]") {
  // Apex of the triangle with sides a = r1 + rc, b = r2 + rc on a base of length d:
  // foot at x = (a² − b² + d²)/(2d) from centre 1, height √(a² − x²).
  const double r1 = 1.125e-3, r2 = 0.375e-3, rc = 15e-6;
  for (double gap : {0.0, 5e-6, 20e-6}) {
    const double d = r1 + r2 + gap;
    const double a = r1 + rc, b = r2 + rc;
    const double x = (a * a - b * b + d * d) / (2 * d);
    const double expect = std::sqrt(a * a - x * x) - rc;
    REQUIRE_THAT(window_radius(r1, r2, d, rc), WithinRel(expect, tol::geometry));
    REQUIRE_THAT(window_radius(r2, r1, d, rc), WithinRel(expect, tol::geometry));
  }
  // The window shrinks with the gap and closes at window_max_gap (≈ 2 rc for big beads).
  double last = 1.0;
  for (double gap = 0.0; gap < 30e-6; gap += 1e-6) {
    const double w = window_radius(r1, r2, r1 + r2 + gap, rc);
    REQUIRE(w <= last);
    last = w;
  }
  const double g_max = window_max_gap(r1, r2, rc);
  REQUIRE(g_max < 2 * rc);
  REQUIRE(g_max > 1.9 * rc);
  REQUIRE_THAT(window_radius(r1, r2, r1 + r2 + g_max, rc), WithinAbs(0.0, tol::geometry * r1));
  REQUIRE(window_radius(r1, r2, r1 + r2 + 2 * rc, rc) == 0.0);
}

TEST_CASE("window without a liquid front is the overlap circle", "[geometry]") {
  // Two spheres of radius R at distance d < 2R meet on a circle of radius √(R² − d²/4).
  const double big_r = 1.0, d = 1.6;
  REQUIRE_THAT(window_radius(big_r, big_r, d, 0.0), WithinRel(std::sqrt(1 - 0.64), tol::geometry));
  REQUIRE_THAT(window_radius(big_r, big_r, 2 * big_r, 0.0), WithinAbs(0.0, tol::geometry));
}
