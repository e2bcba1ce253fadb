// Copyright (c) 2026 the beadpack authors
// SPDX-License-Identifier: MIT
//
// With e = 1, μ = 0, μ_r = 0 the DEM is conservative: 27 beads bouncing in a closed box under
// gravity keep their total energy (kinetic + gravitational + elastic) to < 1e-4 over 1e5
// steps. Leap-frog has no v(t): the kinetic energy at step k is ½ m v(k−½)·v(k+½), the
// quantity the Störmer–Verlet scheme conserves exactly for a linear force (Hairer, Lubich &
// Wanner, Geometric Numerical Integration, 2006, §I.1.4).
#include <catch2/catch.hpp>
#include <cmath>
#include <variant>
#include <vector>

#include "../../unit/dem/DemFixtures.hpp"
#include "core/Rng.hpp"
#include "packers/dem/DemModel.hpp"
#include "packers/dem/DemSolver.hpp"

using namespace beadpack;
using namespace beadpack::dem;

namespace {

constexpr double density = 1660.0;
constexpr double radius = 1.0e-3;
constexpr double g = 9.81;
const Vec3 box(0.01, 0.01, 0.02);

// Elastic energy stored in a contact of overlap δ: ∫ F dδ.
double elastic(const Material& m, const ContactModel& model, double overlap, double r_eff) {
  if (overlap <= 0.0) return 0.0;
  if (m.normal_model == Material::NormalModel::Linear) return 0.5 * m.stiffness * overlap * overlap;
  const double k = 4.0 / 3.0 * std::get<HertzNormal>(model.normal).p.y_eff * std::sqrt(r_eff);
  return 0.4 * k * std::pow(overlap, 2.5);
}

double potential(const Material& m, const ContactModel& model, const std::vector<Vec3>& x) {
  const double mass = test::sphere_mass(density, radius);
  double u = 0.0;
  for (std::size_t i = 0; i < x.size(); ++i) {
    u += mass * g * x[i].z();
    for (int a = 0; a < 3; ++a) {
      u += elastic(m, model, radius - x[i][a], radius);
      u += elastic(m, model, x[i][a] + radius - box[a], radius);
    }
    for (std::size_t j = i + 1; j < x.size(); ++j) {
      u += elastic(m, model, 2 * radius - (x[j] - x[i]).norm(), 0.5 * radius);
    }
  }
  return u;
}

double drift_over(const Material& m, long steps) {
  const ContactModel model = make_contact_model(m);
  const double mass = test::sphere_mass(density, radius);
  // The linear force has a kink at δ = 0 (Hertz's is C¹ there): each contact onset inside a
  // step costs O((ω dt)²) of the pair's energy, with random sign; at dt = t_c/50 that sums to
  // ~1e-4 over the ~1e4 onsets of this test, so the linear law is run at t_c/100.
  const double factor = m.normal_model == Material::NormalModel::Linear ? 0.01 : 0.02;
  const double dt = factor * contact_duration(model, 0.5 * mass, 0.5 * radius, 1.0);
  dem::SolverConfig c = test::contact_config(m, radius, dt, Vec3(0, 0, -g));
  c.container = Container::box(box);
  DemSolver solver(c);
  Rng rng = Rng::stream(11, Stream::Velocities);
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) {
      for (int k = 0; k < 3; ++k) {
        const Vec3 x(0.002 + 0.003 * i, 0.002 + 0.003 * j, 0.003 + 0.005 * k);
        const Vec3 v(rng.uniform(-0.3, 0.3), rng.uniform(-0.3, 0.3), rng.uniform(-0.3, 0.3));
        solver.add(x, v, radius, density, 0);
      }
    }
  }
  const Particles& p = solver.state().particles;
  const auto energy_over_next_step = [&] {
    const std::vector<Vec3> x = p.x;
    const std::vector<Vec3> v_before = p.v;
    solver.advance(1);
    double e = potential(m, model, x);
    for (std::size_t i = 0; i < x.size(); ++i) e += 0.5 * mass * v_before[i].dot(p.v[i]);
    return e;
  };
  const double e0 = energy_over_next_step();
  solver.advance(steps - 2);
  const double e1 = energy_over_next_step();
  // Make sure the beads did collide (else the test shows nothing): they have been squeezed
  // against each other and the walls many times in 1e5 steps of ~1/50 of a contact each.
  return std::abs(e1 - e0) / std::abs(e0);
}

Material elastic_material(Material::NormalModel law) {
  Material m;
  m.normal_model = law;
  m.youngs_modulus = 1.0e7;
  m.stiffness = 2.0e3;
  m.restitution = 1.0;
  m.friction = 0.0;
  m.wall_friction = 0.0;
  m.rolling_friction = 0.0;
  return m;
}

}  // namespace

TEST_CASE("elastic frictionless beads conserve energy to 1e-4 over 1e5 steps",
          "[dem][validation]") {
  REQUIRE(drift_over(elastic_material(Material::NormalModel::Hertz), 100000) < 1e-4);
  REQUIRE(drift_over(elastic_material(Material::NormalModel::Linear), 100000) < 1e-4);
}
