// Copyright (c) 2026 the beadpack authors
// SPDX-License-Identifier: MIT
//
// run_dem end to end on a small pour: the scene checks that refuse what dem does not model,
// and the health of the packing it returns.
#include <catch2/catch.hpp>
#include <string>

#include "DemFixtures.hpp"
#include "core/Errors.hpp"
#include "core/Invariants.hpp"
#include "packers/dem/Dem.hpp"
#include "support/Tolerances.hpp"

using namespace beadpack;
using Catch::Matchers::Contains;

namespace {
const FigureValue& figure(const RunInfo& info, const std::string& key) {
  const FigureValue* v = info.find(key);
  REQUIRE(v != nullptr);
  return *v;
}
}  // namespace

TEST_CASE("dem refuses a scene without [material]", "[dem]") {
  Scene s = test::small_pour();
  s.material.reset();
  SilentProgress quiet;
  REQUIRE_THROWS_AS(run_dem(s, 1, quiet), InputError);
  REQUIRE_THROWS_WITH(run_dem(s, 1, quiet), Contains("[material]"));
}

TEST_CASE("dem refuses dt_factor 1.0 naming the key and the limit, unless allowed", "[dem]") {
  Scene s = test::small_pour();
  s.dem.dt_factor = 1.0;
  SilentProgress quiet;
  REQUIRE_THROWS_AS(run_dem(s, 1, quiet), InputError);
  REQUIRE_THROWS_WITH(run_dem(s, 1, quiet),
                      Contains("dem.dt_factor = 1") && Contains("stable limit"));
  // allow_unstable lets it through the check (the run itself then blows up: a RunError).
  s.dem.allow_unstable = true;
  s.dem.max_time = 0.01;
  REQUIRE_THROWS_AS(run_dem(s, 1, quiet), RunError);
}

TEST_CASE("dem pours a small bed: all beads in, settled, overlaps small", "[dem]") {
  const Scene s = test::small_pour(60);
  SilentProgress quiet;
  const RunResult res = run_dem(s, 7, quiet);
  REQUIRE(res.packing.size() == 60);
  REQUIRE(packing_problems(res.packing).empty());
  REQUIRE(res.info.particles_lost == 0);
  // Hertz at E = 1e7 Pa under a few beads' weight: overlaps of order 1e-4 of a diameter;
  // 1 % would mean the contact law or the time step is broken.
  REQUIRE(res.info.max_overlap_rel < 0.01);
  REQUIRE(max_wall_overlap_rel(res.packing) < 0.01);
  REQUIRE(std::get<double>(figure(res.info, "kinetic_energy")) >= 0.0);
  REQUIRE(std::get<std::int64_t>(figure(res.info, "steps")) > 0);
  // A loose random bed of 60 beads in a 12 mm tube (5 diameters): wall-dominated, the paper's
  // trend puts it below 0.56 (18 mm); anything outside 0.40–0.62 is not a settled bed.
  REQUIRE(res.info.packing_fraction > 0.40);
  REQUIRE(res.info.packing_fraction < 0.62);
}
