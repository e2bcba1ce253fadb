// Copyright (c) 2026 the beadpack authors
// SPDX-License-Identifier: MIT
//
// The contact-law evaluators and the restitution → damping maps, against closed forms.
#include <catch2/catch.hpp>
#include <cmath>
#include <numbers>

#include "packers/dem/ContactLaws.hpp"
#include "packers/dem/DemModel.hpp"
#include "support/Tolerances.hpp"

using namespace beadpack;
using namespace beadpack::dem;
using Catch::Matchers::WithinAbs;
using Catch::Matchers::WithinRel;

namespace {
// The undamped Hertz impact lasts 2 x_m ∫₀¹ du/√(1 − u^{5/2}) = 2 (5/4)^{2/5} · 0.4 B(2/5, 1/2)
// in units of (m*/K)^{2/5} v^{−1/5} (Johnson 1985 §11.4).
double hertz_undamped_duration() {
  const double beta = std::tgamma(0.4) * std::tgamma(0.5) / std::tgamma(0.9);
  return 2.0 * std::pow(1.25, 0.4) * 0.4 * beta;
}
// The dimensionless RK4 impact is accurate to ~1e-7 (step 1/4000 of the duration); 1e-6
// leaves room for the end-point interpolation.
constexpr double ode_tol = 1e-6;
}  // namespace

TEST_CASE("undamped Hertz impact: duration 3.218 and restitution 1", "[dem][laws]") {
  const HertzImpact h = hertz_impact(0.0);
  REQUIRE_THAT(h.duration, WithinRel(hertz_undamped_duration(), ode_tol));
  REQUIRE_THAT(h.restitution, WithinRel(1.0, ode_tol));
}

TEST_CASE("Hertz damping returns the asked restitution", "[dem][laws]") {
  for (double e : {0.1, 0.5, 0.9}) {
    const double eta = hertz_damping_for(e);
    REQUIRE(eta > 0.0);
    // The bisection stops at 1e-10 in η; de/dη is O(1).
    REQUIRE_THAT(hertz_impact(eta).restitution, WithinAbs(e, 1e-8));
  }
  REQUIRE(hertz_damping_for(1.0) == 0.0);
}

TEST_CASE("linear damping ratio: e = exp(−π ξ/√(1−ξ²))", "[dem][laws]") {
  for (double e : {0.2, 0.5, 0.95}) {
    const double xi = linear_damping_ratio(e);
    REQUIRE_THAT(std::exp(-std::numbers::pi * xi / std::sqrt(1.0 - xi * xi)),
                 WithinRel(e, tol::round_off));
  }
}

TEST_CASE("Hertz normal force is 4/3 Y* √R* δ^{3/2} at rest", "[dem][laws]") {
  const HertzNormal law{{5e6, 2e6, 0.0, 1.0, 0.3}};
  const ContactGeometry g{1e-5, 0.0, 1e-5, 1e-3};
  const NormalResult r = evaluate_contact(law, g);
  REQUIRE_THAT(r.force,
               WithinRel(4.0 / 3.0 * 5e6 * std::sqrt(1e-3) * std::pow(1e-5, 1.5), tol::round_off));
  // Mindlin: k_t = 8 G* √(R* δ).
  REQUIRE_THAT(r.k_t, WithinRel(8.0 * 2e6 * std::sqrt(1e-3 * 1e-5), tol::round_off));
}

TEST_CASE("Coulomb slider caps the tangential force at μ F_n and resets the spring",
          "[dem][laws]") {
  const TangentialSpring law{{0.3}};
  const Vec3 n(0, 0, 1);
  NormalResult nr{2.0, 1000.0, 0.0};
  Vec3 shear(0.01, 0, 0);  // k_t s = 10 N ≫ μ F_n = 0.6 N
  const Vec3 f = law.evaluate(shear, n, Vec3::Zero(), nr, 1e-6);
  REQUIRE_THAT(f.norm(), WithinRel(0.6, tol::round_off));
  REQUIRE(f.x() < 0.0);  // opposes the stretch
  REQUIRE_THAT(shear.x(), WithinRel(0.6 / 1000.0, tol::round_off));
  // Below the cap the spring force is −k_t s.
  Vec3 small(1e-4, 0, 0);
  REQUIRE_THAT(law.evaluate(small, n, Vec3::Zero(), nr, 1e-6).x(), WithinRel(-0.1, tol::round_off));
}

TEST_CASE("tangential spring is rotated into the new tangent plane, length kept", "[dem][laws]") {
  const TangentialSpring law{{10.0}};
  Vec3 shear(1e-5, 0, 0);
  const Vec3 n = Vec3(1, 0, 1).normalized();  // the contact has turned by 45°
  law.evaluate(shear, n, Vec3::Zero(), NormalResult{1.0, 1.0, 0.0}, 1e-6);
  REQUIRE_THAT(shear.dot(n), WithinAbs(0.0, tol::few_ulp * shear.norm()));
  REQUIRE_THAT(shear.norm(), WithinRel(1e-5, tol::round_off));
}

TEST_CASE("a small turn of the contact keeps the spring's length to round-off (series branch)",
          "[dem][laws]") {
  const TangentialSpring law{{10.0}};
  // Turns of 1e-6 rad (a typical step), 3e-3 rad (q ≈ 1e-5, where the series hands over to
  // the square root) and 1e-2 rad: the rotated spring lies in the plane with its old length.
  // round_off (1e-12) is ~1e4 ulp: the series' own error is below q³/16 ≈ 1e-16.
  for (double angle : {1e-6, 3.16e-3, 3.17e-3, 1e-2}) {
    Vec3 shear(2e-5, 1e-5, 0);
    const double length = shear.norm();
    const Vec3 n = Vec3(std::sin(angle), 0, std::cos(angle));
    law.evaluate(shear, n, Vec3::Zero(), NormalResult{1.0, 1.0, 0.0}, 1e-6);
    REQUIRE_THAT(shear.dot(n), WithinAbs(0.0, tol::few_ulp * length));
    REQUIRE_THAT(shear.norm(), WithinRel(length, tol::round_off));
  }
}

TEST_CASE("rolling torque: μ_r R* F_n against the rolling spin, never reversing it",
          "[dem][laws]") {
  const RollingModelA law{{0.1}};
  const Vec3 n(0, 0, -1);
  // Fast spin: the full torque, torsion (spin about n) ignored.
  const Vec3 m = law.evaluate(n, Vec3(0, 100.0, 7.0), 1e-3, 2.0, 1.0, 1e-6);
  REQUIRE_THAT(m.y(), WithinRel(-0.1 * 1e-3 * 2.0, tol::round_off));
  REQUIRE_THAT(m.z(), WithinAbs(0.0, tol::few_ulp * std::abs(m.y())));
  // Slow spin: limited to what stops it in one step, ω/(dt Σ 1/I).
  const Vec3 slow = law.evaluate(n, Vec3(0, 1e-8, 0), 1e-3, 2.0, 1e3, 1e-6);
  REQUIRE_THAT(slow.y(), WithinRel(-1e-8 / (1e-6 * 1e3), tol::round_off));
  REQUIRE(law.evaluate(n, Vec3::Zero(), 1e-3, 2.0, 1.0, 1e-6).isZero());
}
