// Copyright (c) 2026 the beadpack authors
// SPDX-License-Identifier: MIT
// Closed-form drop-and-roll rest positions against hand-derived geometry.
#include <catch2/catch.hpp>
#include <cmath>
#include <numbers>

#include "geometry/RestPosition.hpp"
#include "geometry/RestRoots.hpp"
#include "support/Tolerances.hpp"

using namespace beadpack;
using Catch::Matchers::WithinAbs;
using Catch::Matchers::WithinRel;

namespace {
// Residual of a centre against a support surface, m.
double off_sphere(const Vec3& p, const CentreSphere& s) { return (p - s.c).norm() - s.R; }
double off_plane(const Vec3& p, const CentrePlane& q) { return q.n.dot(p) - q.offset; }
double off_cylinder(const Vec3& p, double W) { return std::hypot(p.x(), p.y()) - W; }
// Near a smooth extremum f moves by (Δx)²·f''/2, which round-off hides below Δx ≈ √ε ≈ 1.5e-8:
// no search can place it closer from values of f.
constexpr double extremum_location = 1e-7;
}  // namespace

TEST_CASE("the extremum search finds known minima and maxima", "[geometry][rest]") {
  CHECK_THAT(golden_extremum([](double x) { return std::cos(x); }, 2.0, 4.0, true),
             WithinAbs(std::numbers::pi, extremum_location));
  CHECK_THAT(golden_extremum([](double x) { return std::sin(x); }, 0.5, 2.5, false),
             WithinAbs(0.5 * std::numbers::pi, extremum_location));
  // A minimum at an end of the interval: the search closes in on that end.
  CHECK_THAT(golden_extremum([](double x) { return (x - 0.2) * (x - 0.2); }, 0.3, 1.0, true),
             WithinAbs(0.3, extremum_location));
}

TEST_CASE("a cos φ + b sin φ = c: both roots, tangency, none", "[geometry][rest]") {
  std::array<double, 2> r{};
  // cos φ = 0.5: φ = ±π/3.
  REQUIRE(solve_cos_sin(1.0, 0.0, 0.5, r) == 2);
  CHECK_THAT(std::min(r[0], r[1]), WithinAbs(-std::numbers::pi / 3, tol::round_off));
  CHECK_THAT(std::max(r[0], r[1]), WithinAbs(std::numbers::pi / 3, tol::round_off));
  // sin φ = 1: one root, π/2.
  REQUIRE(solve_cos_sin(0.0, 2.0, 2.0, r) == 1);
  CHECK_THAT(r[0], WithinAbs(std::numbers::pi / 2, tol::round_off));
  REQUIRE(solve_cos_sin(1.0, 1.0, 1.5, r) == 0);  // |c| > sqrt(a² + b²)
}

TEST_CASE("the groove of two spheres is the circle on both", "[geometry][rest]") {
  const CentreSphere a{Vec3(0.1, -0.3, 0.2), 1.7};
  const CentreSphere b{Vec3(1.2, 0.4, 0.9), 1.3};
  const auto c = sphere_sphere_circle(a, b);
  REQUIRE(c);
  CHECK(c->e1.z() == 0.0);  // e1 horizontal
  CHECK(c->e2.z() >= 0.0);
  for (double phi : {-3.0, -1.0, 0.0, 0.7, 2.5}) {
    const Vec3 p = c->at(phi);
    CHECK_THAT(off_sphere(p, a), WithinAbs(0.0, tol::round_off));
    CHECK_THAT(off_sphere(p, b), WithinAbs(0.0, tol::round_off));
    CHECK_THAT(c->angle_of(p), WithinAbs(phi, tol::round_off));
  }
  CHECK_FALSE(sphere_sphere_circle(a, {Vec3(9, 0, 0), 1.0}));  // too far apart
}

TEST_CASE("a falling centre meets a sphere at its upper root", "[geometry][rest]") {
  const CentreSphere a{Vec3(1, 2, 3), 2.0};
  // Horizontal offset (0.96, 1.28): |h| = 2 · 0.8 → height 3 + 2 · 0.6.
  const auto z = drop_height(1.96, 3.28, a);
  REQUIRE(z);
  CHECK_THAT(*z, WithinAbs(4.2, tol::round_off));
  CHECK_FALSE(drop_height(3.5, 2, a));
}

TEST_CASE("a sphere on three equal touching spheres sits at the tetrahedron height",
          "[geometry][rest]") {
  // Equal spheres of radius a on the base, centres an equilateral triangle of side 2a; the
  // sphere on top is the apex of a regular tetrahedron of edge 2a: height 2a·sqrt(2/3).
  const double a = 1.1e-3;
  const double R = 2.0 * a;
  const Vec3 c1(0, 0, a), c2(2 * a, 0, a), c3(a, std::sqrt(3.0) * a, a);
  const Vec3 centroid = (c1 + c2 + c3) / 3.0;
  const auto p = rest_on_three_spheres({c1, R}, {c2, R}, {c3, R}, centroid + Vec3(0, 0, a));
  REQUIRE(p);
  CHECK_THAT(p->z(), WithinRel(a + 2.0 * a * std::sqrt(2.0 / 3.0), tol::round_off));
  CHECK_THAT(p->x(), WithinAbs(centroid.x(), tol::round_off * a));
  CHECK_THAT(p->y(), WithinAbs(centroid.y(), tol::round_off * a));
  // The mirror solution, below the plane of the centres.
  const auto q = rest_on_three_spheres({c1, R}, {c2, R}, {c3, R}, centroid - Vec3(0, 0, a));
  REQUIRE(q);
  CHECK_THAT(q->z(), WithinRel(a - 2.0 * a * std::sqrt(2.0 / 3.0), tol::round_off));
}

TEST_CASE("a sphere on two spheres against a flat wall", "[geometry][rest]") {
  // Two spheres of radius a at x = b, y = ±Δ/2 on the base; a sphere of radius a against the
  // wall x = 0 (centre plane x = a) between them. In the plane y = 0 the groove is the circle
  // of radius ρ = sqrt(4a² − Δ²/4) about (b, a): it meets x = a at z = a + sqrt(ρ² − (b − a)²).
  const double a = 1.0, b = 1.5, delta = 2.4;
  const double rho = std::sqrt(4 * a * a - delta * delta / 4);
  const CentreSphere s1{Vec3(b, -delta / 2, a), 2 * a};
  const CentreSphere s2{Vec3(b, delta / 2, a), 2 * a};
  const CentrePlane wall{Vec3::UnitX(), a};
  const auto p = rest_on_two_spheres_and_plane(s1, s2, wall, Vec3(a, 0, 3 * a));
  REQUIRE(p);
  CHECK_THAT(p->x(), WithinAbs(a, tol::round_off));
  CHECK_THAT(p->y(), WithinAbs(0.0, tol::round_off));
  CHECK_THAT(p->z(), WithinAbs(a + std::sqrt(rho * rho - (b - a) * (b - a)), tol::round_off));
}

TEST_CASE("a sphere on one sphere in the corner of the base and a flat wall", "[geometry][rest]") {
  // Support radius 0.5 at (2, 0, 0.5); mover radius 1 touches the base (z = 1) and the wall
  // x = 0 (x = 1): the centre distance 1.5 gives (y)² = 1.5² − (2 − 1)² − (1 − 0.5)² = 1.
  const CentreSphere s{Vec3(2, 0, 0.5), 1.5};
  const auto p =
      rest_on_sphere_and_two_planes(s, {Vec3::UnitX(), 1.0}, {Vec3::UnitZ(), 1.0}, Vec3(1, 0.9, 1));
  REQUIRE(p);
  CHECK_THAT(p->x(), WithinAbs(1.0, tol::round_off));
  CHECK_THAT(p->y(), WithinAbs(1.0, tol::round_off));
  CHECK_THAT(p->z(), WithinAbs(1.0, tol::round_off));
}

TEST_CASE("a sphere on one sphere in the corner of the base and the cylinder wall",
          "[geometry][rest]") {
  // Vessel radius 10, mover radius 1 (W = 9, base plane z = 1); support radius 0.5 at
  // (8, 0, 0.5): the centre lies on the circles |p_xy| = 9 and |p_xy − (8, 0)| = sqrt(1.5² − 0.5²).
  const double W = 9.0;
  const double d2 = 1.5 * 1.5 - 0.5 * 0.5;
  const double x = (W * W - d2 + 64.0) / 16.0;
  const double y = std::sqrt(W * W - x * x);
  const auto p =
      rest_on_sphere_plane_cylinder({Vec3(8, 0, 0.5), 1.5}, {Vec3::UnitZ(), 1.0}, W, Vec3(9, 1, 1));
  REQUIRE(p);
  CHECK_THAT(p->x(), WithinAbs(x, tol::geometry));
  CHECK_THAT(p->y(), WithinAbs(y, tol::geometry));
  CHECK_THAT(p->z(), WithinAbs(1.0, tol::round_off));
  CHECK_THAT(off_cylinder(*p, W), WithinAbs(0.0, tol::round_off * W));
}

TEST_CASE("a sphere on two spheres against the cylinder wall", "[geometry][rest]") {
  // No short closed form: the circle of the two spheres meets the cylinder at the roots of a
  // trigonometric quartic. The answer must lie on all three surfaces to round-off.
  const double W = 5.0;
  const CentreSphere s1{Vec3(3.8, -0.9, 1.0), 2.0};
  const CentreSphere s2{Vec3(3.9, 1.1, 1.2), 2.0};
  const auto p = rest_on_two_spheres_and_cylinder(s1, s2, W, Vec3(5, 0, 3));
  REQUIRE(p);
  CHECK_THAT(off_sphere(*p, s1), WithinAbs(0.0, tol::round_off * W));
  CHECK_THAT(off_sphere(*p, s2), WithinAbs(0.0, tol::round_off * W));
  CHECK_THAT(off_cylinder(*p, W), WithinAbs(0.0, tol::round_off * W));
  CHECK(p->z() > 1.0);  // the upper of the solutions, near the hint
}

TEST_CASE("circle meets cylinder finds two roots that are close together", "[geometry][rest]") {
  // A horizontal circle of radius 1 centred at (4 + 2e-4, 0, 0) poking through the cylinder
  // W = 5 by a tiny depth: two roots only ~0.03 rad apart, between the 64 samples.
  const CentreSphere s{Vec3(4.0 + 2e-4, 0, 0), 1.0};
  const auto c = sphere_plane_circle(s, {Vec3::UnitZ(), 0.0});
  REQUIRE(c);
  std::array<double, 4> phi{};
  const int n = circle_meets_cylinder(*c, 5.0, phi);
  REQUIRE(n == 2);
  for (int k = 0; k < n; ++k) {
    CHECK_THAT(off_cylinder(c->at(phi[static_cast<std::size_t>(k)]), 5.0),
               WithinAbs(0.0, tol::round_off * 5));
  }
  // And the plane, as a check of the flat-wall form.
  std::array<double, 2> q{};
  REQUIRE(circle_meets_plane(*c, {Vec3::UnitX(), 4.5}, q) == 2);
  CHECK_THAT(off_plane(c->at(q[0]), {Vec3::UnitX(), 4.5}), WithinAbs(0.0, tol::round_off));
}
