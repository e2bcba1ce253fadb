// Copyright (c) 2026 the beadpack authors
// SPDX-License-Identifier: MIT
//
// Time step derivation and the stability limit.
#include <catch2/catch.hpp>
#include <cmath>
#include <numbers>

#include "DemFixtures.hpp"
#include "core/Errors.hpp"
#include "packers/dem/DemModel.hpp"
#include "support/Tolerances.hpp"

using namespace beadpack;
using namespace beadpack::dem;
using Catch::Matchers::Contains;
using Catch::Matchers::WithinRel;

TEST_CASE("linear contact duration is π/ω_d", "[dem][timestep]") {
  Material m;
  m.normal_model = Material::NormalModel::Linear;
  m.stiffness = 1e4;
  m.restitution = 0.5;
  const ContactModel model = make_contact_model(m);
  const double xi = linear_damping_ratio(0.5);
  const double expected = std::numbers::pi / (std::sqrt(1e4 / 2e-6) * std::sqrt(1 - xi * xi));
  REQUIRE_THAT(contact_duration(model, 2e-6, 1e-3, 3.0), WithinRel(expected, tol::round_off));
}

TEST_CASE("stable dt_factor: linear 2(√(1+ξ²)−ξ)√(1−ξ²)/(π√2)", "[dem][timestep]") {
  Material m;
  m.normal_model = Material::NormalModel::Linear;
  m.restitution = 0.5;
  const double xi = linear_damping_ratio(0.5);
  const double expected = 2.0 * (std::sqrt(1 + xi * xi) - xi) * std::sqrt(1 - xi * xi) /
                          (std::numbers::pi * std::sqrt(2.0));
  REQUIRE_THAT(stable_dt_factor(make_contact_model(m)), WithinRel(expected, tol::round_off));
  // Hertz with tangential springs is stiffer per contact duration: a lower limit, and the
  // default 0.02 is well inside it while 1.0 is not.
  Material h;
  const double hertz = stable_dt_factor(make_contact_model(h));
  REQUIRE(hertz < expected);
  REQUIRE(hertz > 0.02);
  REQUIRE(hertz < 1.0);
}

TEST_CASE("dt comes from the shortest contact: the smallest species against itself",
          "[dem][timestep]") {
  Scene s = test::small_pour();
  Species S = s.species[0];
  S.name = "S";
  S.diameter = SizeDistribution::uniform(0.5e-3, 1.0e-3);
  s.species.push_back(S);
  s.composition.volume_fractions = {0.75, 0.25};
  const ContactModel model = make_contact_model(*s.material);
  const TimeStep ts = derive_time_step(s, model);
  REQUIRE(ts.limiting == "S-S");
  const double r = 0.25e-3;
  const double m = test::sphere_mass(1660.0, r);
  REQUIRE_THAT(
      ts.contact_duration,
      WithinRel(contact_duration(model, 0.5 * m, 0.5 * r, ts.impact_speed), tol::round_off));
  REQUIRE_THAT(ts.dt, WithinRel(s.dem.dt_factor * ts.contact_duration, tol::round_off));
  // Free fall from the top (0.03 m) after insertion at 0.5 + 0.05 m/s.
  REQUIRE_THAT(
      ts.impact_speed,
      WithinRel(std::sqrt(0.55 * 0.55 + 2 * 0.05 * 0.05 + 2 * 9.81 * 0.03), tol::round_off));
}

TEST_CASE("a dt_factor above the limit is refused with the limit, unless allowed",
          "[dem][timestep]") {
  Scene s = test::small_pour();
  const ContactModel model = make_contact_model(*s.material);
  s.dem.dt_factor = 1.0;
  REQUIRE_THROWS_AS(derive_time_step(s, model), InputError);
  REQUIRE_THROWS_WITH(derive_time_step(s, model),
                      Contains("dem.dt_factor = 1") &&
                          Contains(format_value(stable_dt_factor(model))) &&
                          Contains("dem.allow_unstable"));
  s.dem.allow_unstable = true;
  REQUIRE_NOTHROW(derive_time_step(s, model));
}
