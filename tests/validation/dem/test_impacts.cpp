// Copyright (c) 2026 the beadpack authors
// SPDX-License-Identifier: MIT
//
// Head-on impacts through the full solver (kernel, leap-frog, walls) against closed forms:
// linear spring–dashpot t_c = π/ω_d and e exact; Hertz t_c = 3.218 (m*/K)^{2/5} v^{−1/5}
// undamped (Johnson, Contact Mechanics 1985, §11.4), and the scene's restitution when damped.
#include <catch2/catch.hpp>
#include <cmath>
#include <numbers>

#include "../../unit/dem/DemFixtures.hpp"
#include "packers/dem/DemModel.hpp"
#include "packers/dem/DemSolver.hpp"

using namespace beadpack;
using namespace beadpack::dem;
using Catch::Matchers::WithinRel;

namespace {

constexpr double density = 1660.0;
constexpr double radius = 1.0e-3;
// 2000 steps per contact: the duration is counted in whole steps (1/2000) and the dashpot
// sees the half-step-old velocity (an O(dt/t_c) error in e): 2e-3 bounds both.
constexpr double steps_per_contact = 2000.0;
constexpr double impact_tol = 2e-3;

struct Impact {
  double duration;     // s
  double restitution;  // rebound over approach speed
};

// Two equal spheres meeting head on at ±v0 (no gravity), or (`wall`) one sphere hitting the
// base at v0. Counts the steps with overlap.
Impact impact(const Material& m, double v0, bool wall) {
  const ContactModel model = make_contact_model(m);
  const double mass = test::sphere_mass(density, radius);
  const double speed = wall ? v0 : 2.0 * v0;
  const double tc = wall ? contact_duration(model, mass, radius, speed)
                         : contact_duration(model, 0.5 * mass, 0.5 * radius, speed);
  const double dt = tc / steps_per_contact;
  DemSolver solver(test::contact_config(m, radius, dt, Vec3::Zero()));
  const double gap = 20.0 * v0 * dt;  // a few steps of free flight first
  if (wall) {
    solver.add(Vec3(0.025, 0.025, radius + gap), Vec3(0, 0, -v0), radius, density, 0);
  } else {
    solver.add(Vec3(0.025 - radius - gap, 0.025, 0.025), Vec3(v0, 0, 0), radius, density, 0);
    solver.add(Vec3(0.025 + radius + gap, 0.025, 0.025), Vec3(-v0, 0, 0), radius, density, 0);
  }
  const Particles& p = solver.state().particles;
  const auto overlap = [&] {
    return wall ? radius - p.x[0].z() : 2.0 * radius - (p.x[1] - p.x[0]).norm();
  };
  long in_contact = 0;
  bool started = false;
  for (long step = 0; step < 10 * static_cast<long>(steps_per_contact); ++step) {
    solver.advance(1);
    if (overlap() > 0.0) {
      started = true;
      ++in_contact;
    } else if (started) {
      break;
    }
  }
  const double rebound = wall ? p.v[0].z() : p.v[1].x() - p.v[0].x();
  return {static_cast<double>(in_contact) * dt, rebound / speed};
}

Material linear(double e) {
  Material m;
  m.normal_model = Material::NormalModel::Linear;
  m.stiffness = 2.0e3;
  m.restitution = e;
  m.friction = 0.0;
  m.wall_friction = 0.0;
  return m;
}

Material hertz(double e) {
  Material m;
  m.normal_model = Material::NormalModel::Hertz;
  m.youngs_modulus = 1.0e7;
  m.poisson_ratio = 0.3;
  m.restitution = e;
  m.friction = 0.0;
  m.wall_friction = 0.0;
  return m;
}

double hertz_duration_closed_form(double m_eff, double r_eff, double y_eff, double v) {
  const double beta = std::tgamma(0.4) * std::tgamma(0.5) / std::tgamma(0.9);
  const double tau = 2.0 * std::pow(1.25, 0.4) * 0.4 * beta;  // 3.218
  const double k = 4.0 / 3.0 * y_eff * std::sqrt(r_eff);
  return tau * std::pow(m_eff / k, 0.4) * std::pow(v, -0.2);
}

}  // namespace

TEST_CASE("linear sphere–sphere impact: t_c = π/ω_d and restitution e", "[dem][validation]") {
  const double mass = test::sphere_mass(density, radius);
  for (double e : {0.5, 0.9}) {
    const Impact i = impact(linear(e), 0.5, false);
    const double xi = linear_damping_ratio(e);
    const double omega = std::sqrt(2.0e3 / (0.5 * mass));
    REQUIRE_THAT(i.duration,
                 WithinRel(std::numbers::pi / (omega * std::sqrt(1 - xi * xi)), impact_tol));
    REQUIRE_THAT(i.restitution, WithinRel(e, impact_tol));
  }
}

TEST_CASE("linear sphere–base impact: t_c = π/ω_d with m* = m and restitution e",
          "[dem][validation]") {
  const double mass = test::sphere_mass(density, radius);
  const Impact i = impact(linear(0.5), 0.5, true);
  const double xi = linear_damping_ratio(0.5);
  REQUIRE_THAT(
      i.duration,
      WithinRel(std::numbers::pi / (std::sqrt(2.0e3 / mass) * std::sqrt(1 - xi * xi)), impact_tol));
  REQUIRE_THAT(i.restitution, WithinRel(0.5, impact_tol));
}

TEST_CASE("Hertz sphere–sphere impact: closed-form duration when elastic, e when damped",
          "[dem][validation]") {
  const double mass = test::sphere_mass(density, radius);
  const double y_eff = 1.0e7 / (2.0 * (1.0 - 0.09));
  for (double v0 : {0.2, 1.0}) {
    const Impact elastic = impact(hertz(1.0), v0, false);
    REQUIRE_THAT(
        elastic.duration,
        WithinRel(hertz_duration_closed_form(0.5 * mass, 0.5 * radius, y_eff, 2 * v0), impact_tol));
    REQUIRE_THAT(elastic.restitution, WithinRel(1.0, impact_tol));
    // Speed-independent restitution (Tsuji's δ^{1/4} damping), at 0.2 and 1 m/s alike.
    const Impact damped = impact(hertz(0.5), v0, false);
    REQUIRE_THAT(damped.restitution, WithinRel(0.5, impact_tol));
    REQUIRE(damped.duration > elastic.duration);
  }
}

TEST_CASE("Hertz sphere–base impact: R* = r, m* = m", "[dem][validation]") {
  const double mass = test::sphere_mass(density, radius);
  const double y_eff = 1.0e7 / (2.0 * (1.0 - 0.09));
  const Impact elastic = impact(hertz(1.0), 0.7, true);
  REQUIRE_THAT(elastic.duration,
               WithinRel(hertz_duration_closed_form(mass, radius, y_eff, 0.7), impact_tol));
  const Impact damped = impact(hertz(0.3), 0.7, true);
  REQUIRE_THAT(damped.restitution, WithinRel(0.3, impact_tol));
}
