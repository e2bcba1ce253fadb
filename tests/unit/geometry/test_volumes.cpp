// Copyright (c) 2026 the beadpack authors
// SPDX-License-Identifier: MIT
#include <catch2/catch.hpp>
#include <cmath>
#include <numbers>

#include "geometry/SphereVolumes.hpp"
#include "support/Tolerances.hpp"

using namespace beadpack;
using Catch::Matchers::WithinAbs;
using Catch::Matchers::WithinRel;

namespace {
constexpr double pi = std::numbers::pi;

// Composite Simpson on [a, b] with n (even) intervals: the independent numeric integration
// the closed forms are checked against.
template <class F>
double simpson(F&& f, double a, double b, int n) {
  const double h = (b - a) / n;
  double s = f(a) + f(b);
  for (int i = 1; i < n; ++i) s += (i % 2 ? 4.0 : 2.0) * f(a + i * h);
  return s * h / 3.0;
}

// Sphere ∩ cylinder ∩ slab sliced along x instead of z: at each x the cylinder is the band
// |y| ≤ √(R² − x²), so the slice is a disc ∩ rectangle — a different decomposition from the
// one under test. Simpson on a kinked integrand converges like h^1.5: 4e5 intervals give
// ≈ 1e-8 relative.
double cylinder_by_x_slices(const Vec3& c, double r, double big_r, double z0, double z1) {
  const double a = std::max(c.x() - r, -big_r);
  const double b = std::min(c.x() + r, big_r);
  if (b <= a) return 0.0;
  return simpson(
      [&](double x) {
        const double s = std::sqrt(std::max(0.0, r * r - (x - c.x()) * (x - c.x())));
        const double w = std::sqrt(std::max(0.0, big_r * big_r - x * x));
        return disc_rect_area(c.y(), c.z(), s, -w, w, z0, z1);
      },
      a, b, 400000);
}

double box_by_x_slices(const Vec3& c, double r, const Vec3& lo, const Vec3& hi) {
  const double a = std::max(c.x() - r, lo.x());
  const double b = std::min(c.x() + r, hi.x());
  if (b <= a) return 0.0;
  return simpson(
      [&](double x) {
        const double s = std::sqrt(std::max(0.0, r * r - (x - c.x()) * (x - c.x())));
        return disc_rect_area(c.y(), c.z(), s, lo.y(), hi.y(), lo.z(), hi.z());
      },
      a, b, 400000);
}

// Tolerance of the Simpson oracle above (its own error, not the kernel's).
constexpr double simpson_rel = 1e-7;
}  // namespace

TEST_CASE("disc ∩ disc areas: containment, disjoint, equal-circle lens", "[geometry]") {
  REQUIRE_THAT(disc_disc_area(1.0, 3.0, 1.5), WithinRel(pi, tol::round_off));
  REQUIRE_THAT(disc_disc_area(3.0, 1.0, 1.5), WithinRel(pi, tol::round_off));
  REQUIRE(disc_disc_area(1.0, 1.0, 2.0) == 0.0);
  for (double d : {0.1, 0.7, 1.3, 1.9}) {
    // Two unit circles d apart: 2 acos(d/2) − (d/2)√(4 − d²).
    const double lens = 2.0 * std::acos(0.5 * d) - 0.5 * d * std::sqrt(4.0 - d * d);
    REQUIRE_THAT(disc_disc_area(1.0, 1.0, d), WithinRel(lens, tol::geometry));
  }
  // A small disc centred on a huge circle is cut almost in half.
  REQUIRE_THAT(disc_disc_area(1.0, 1e6, 1e6), WithinRel(0.5 * pi, 1e-6));
}

TEST_CASE("disc ∩ rectangle areas against segments and quadrants", "[geometry]") {
  const double s = 2.0;
  REQUIRE_THAT(disc_rect_area(0, 0, s, 0, unbounded, 0, unbounded), WithinRel(pi, tol::round_off));
  REQUIRE_THAT(disc_rect_area(0, 0, s, -unbounded, unbounded, 0, unbounded),
               WithinRel(2.0 * pi, tol::round_off));
  // Segment cut off by the line x = h: s² acos(h/s) − h √(s² − h²).
  for (double h : {-1.5, -0.3, 0.0, 0.8, 1.9}) {
    const double seg = s * s * std::acos(h / s) - h * std::sqrt(s * s - h * h);
    REQUIRE_THAT(disc_rect_area(0, 0, s, h, unbounded, -unbounded, unbounded),
                 WithinRel(seg, tol::geometry));
  }
  // A rectangle cutting through the disc, against a numeric integral of clipped chords.
  const double x0 = -0.7, x1 = 1.6, y0 = -1.1, y1 = 0.9;
  const double cx = 0.2, cy = -0.3;
  const double expect = simpson(
      [&](double x) {
        const double w = std::sqrt(std::max(0.0, s * s - (x - cx) * (x - cx)));
        return std::max(0.0, std::min(y1, cy + w) - std::max(y0, cy - w));
      },
      x0, x1, 400000);
  REQUIRE_THAT(disc_rect_area(cx, cy, s, x0, x1, y0, y1), WithinRel(expect, simpson_rel));
}

TEST_CASE("sphere ∩ slab: caps in closed form", "[geometry]") {
  const double r = 1.5;
  const double v = 4.0 / 3.0 * pi * r * r * r;
  REQUIRE_THAT(sphere_slab_volume(0.0, r, -unbounded, 0.0), WithinRel(0.5 * v, tol::round_off));
  REQUIRE_THAT(sphere_slab_volume(0.0, r, -10, 10), WithinRel(v, tol::round_off));
  // Cap of height h: π h² (3r − h)/3.
  const double h = 0.4;
  REQUIRE_THAT(sphere_slab_volume(2.0, r, 2.0 + r - h, unbounded),
               WithinRel(pi * h * h * (3 * r - h) / 3.0, tol::round_off));
  // Against numeric integration of slice areas π(r² − t²).
  const double expect = simpson([&](double t) { return pi * (r * r - t * t); }, -0.9, 0.35, 1000);
  REQUIRE_THAT(sphere_slab_volume(0.0, r, -0.9, 0.35), WithinRel(expect, tol::round_off));
}

TEST_CASE("sphere ∩ cylinder: coaxial closed form and numeric integration", "[geometry]") {
  const double r = 1.0;
  // Coaxial: 4π/3 (r³ − (r² − R²)^{3/2}).
  for (double big_r : {0.2, 0.6, 0.99}) {
    const double expect = 4.0 / 3.0 * pi * (r * r * r - std::pow(r * r - big_r * big_r, 1.5));
    REQUIRE_THAT(sphere_cylinder_volume(Vec3(0, 0, 5), r, big_r, -unbounded, unbounded),
                 WithinRel(expect, tol::geometry));
  }
  // Off-axis spheres crossing the wall, with and without a slab cutting them too.
  struct Case {
    Vec3 c;
    double big_r, z0, z1;
  };
  const Case cases[] = {
      {Vec3(9.5, 0.0, 0.0), 10.0, -unbounded, unbounded},  // near the wall of a wide vessel
      {Vec3(6.0, 8.0, 0.3), 10.2, -unbounded, unbounded},  // the wall cuts past the centre
      {Vec3(0.3, 0.2, 0.0), 0.5, -unbounded, unbounded},   // cylinder thinner than the sphere
      {Vec3(0.7, -0.4, 1.0), 1.2, 0.6, 1.8},               // wall, base and top all cut
      {Vec3(2.5, 0.0, 0.0), 2.0, -0.2, 0.1},               // thin slab across the tangency
      {Vec3(1.0, 0.0, 0.0), 2.0, -unbounded, unbounded},   // internally tangent (d + r = R)
  };
  for (const auto& k : cases) {
    const double expect = cylinder_by_x_slices(k.c, r, k.big_r, k.z0, k.z1);
    INFO("centre " << k.c.transpose() << " R " << k.big_r);
    REQUIRE_THAT(sphere_cylinder_volume(k.c, r, k.big_r, k.z0, k.z1),
                 WithinRel(expect, simpson_rel));
  }
  REQUIRE(sphere_cylinder_volume(Vec3(3.1, 0, 0), r, 2.0, -unbounded, unbounded) == 0.0);
}

TEST_CASE("sphere ∩ box: faces, edges, corners", "[geometry]") {
  const double r = 1.0;
  const double v = 4.0 / 3.0 * pi;
  const Vec3 lo(0, 0, 0), hi(10, 10, 10);
  REQUIRE_THAT(sphere_box_volume(Vec3(0, 0, 0), r, lo, hi), WithinRel(v / 8, tol::geometry));
  REQUIRE_THAT(sphere_box_volume(Vec3(0, 5, 0), r, lo, hi), WithinRel(v / 4, tol::geometry));
  REQUIRE_THAT(sphere_box_volume(Vec3(5, 0, 5), r, lo, hi), WithinRel(v / 2, tol::round_off));
  REQUIRE_THAT(sphere_box_volume(Vec3(5, 5, 5), r, lo, hi), WithinRel(v, tol::round_off));
  const Vec3 centres[] = {Vec3(0.3, 9.6, 0.5), Vec3(-0.4, 0.2, 5.0), Vec3(9.9, 9.2, 9.5)};
  for (const auto& c : centres) {
    INFO("centre " << c.transpose());
    REQUIRE_THAT(sphere_box_volume(c, r, lo, hi),
                 WithinRel(box_by_x_slices(c, r, lo, hi), simpson_rel));
  }
  // Open sides (periodic axes) behave as no face at all.
  const Vec3 open_lo(-unbounded, 0, -unbounded), open_hi(unbounded, 10, unbounded);
  REQUIRE_THAT(sphere_box_volume(Vec3(0, 0, 0), r, open_lo, open_hi),
               WithinRel(v / 2, tol::round_off));
}
