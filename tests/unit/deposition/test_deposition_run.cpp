// Copyright (c) 2026 the beadpack authors
// SPDX-License-Identifier: MIT
// run_deposition as a packer: its input checks, its own packing fraction, its figures and
// its invariants in the cylinder (the paper's vessel shape).
#include <catch2/catch.hpp>
#include <cmath>
#include <numbers>

#include "core/Errors.hpp"
#include "core/Invariants.hpp"
#include "packers/deposition/Deposition.hpp"
#include "support/Tolerances.hpp"

using namespace beadpack;
using Catch::Matchers::WithinAbs;

namespace {

Scene mono_box(std::size_t count, Vec3 size, std::array<bool, 3> periodic) {
  Scene s;
  s.name = "unit";
  s.container = Container::box(size, periodic);
  s.species.push_back({"L", 1000.0, SizeDistribution::fixed(1e-3)});
  s.composition.volume_fractions = {1.0};
  s.composition.count = count;
  return s;
}

}  // namespace

TEST_CASE("deposition refuses scenes it cannot pack, naming the key", "[deposition]") {
  SilentProgress quiet;
  // The counts and a bead fitting the vessel are validate()'s checks (tests/unit/scene).
  Scene s = mono_box(10, Vec3(0.01, 0.01, 0.05), {true, true, true});
  REQUIRE_THROWS_WITH(run_deposition(s, 1, quiet), Catch::Contains("periodic"));
  s = mono_box(10, Vec3(0.0025, 0.01, 0.05), {true, true, false});  // periodic side < 3 d
  REQUIRE_THROWS_AS(run_deposition(s, 1, quiet), InputError);
}

TEST_CASE("a sphere that needs more roll steps than max_rolls is an error naming it",
          "[deposition]") {
  SilentProgress quiet;
  Scene s = mono_box(200, Vec3(0.01, 0.01, 0.05), {true, true, false});
  s.deposition.max_rolls = 2;  // fall + one roll: the first sphere to land on two others fails
  REQUIRE_THROWS_AS(run_deposition(s, 1, quiet), RunError);
  REQUIRE_THROWS_WITH(run_deposition(s, 1, quiet),
                      Catch::Contains("max_rolls = 2") && Catch::Contains("sphere"));
}

TEST_CASE("a binary polydisperse pour into a cylinder: inside, no overlap, all supported",
          "[deposition]") {
  // The paper's bead sizes (L 2.0–2.5 mm, S 0.5–1.0 mm, 25 vol% S) in a 15 mm cylinder, 3000
  // beads: a bed that reaches the wall everywhere, where the curved-wall geometry is used.
  SilentProgress quiet;
  Scene s;
  s.name = "unit-cylinder";
  s.container = Container::cylinder(0.015, 0.05);
  s.species.push_back({"L", 1660.0, SizeDistribution::normal(2.25e-3, 0.11e-3, 2.0e-3, 2.5e-3)});
  s.species.push_back({"S", 1660.0, SizeDistribution::normal(0.75e-3, 0.08e-3, 0.5e-3, 1.0e-3)});
  s.composition.volume_fractions = {0.75, 0.25};
  s.composition.count = 3000;
  const RunResult run = run_deposition(s, 5, quiet);
  const Packing& p = run.packing;
  REQUIRE(p.size() == 3000);
  CHECK(packing_problems(p).empty());
  CHECK(find_overlaps(p, tol::hard_overlap_rel).empty());
  CHECK(max_wall_overlap_rel(p) <= tol::hard_overlap_rel);
  CHECK(std::get<std::int64_t>(*run.info.find("unstable_count")) == 0);
  // Many beads lean on the wall: the curved-wall paths were exercised.
  int on_wall = 0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    if (std::abs(std::hypot(p.x[i].x(), p.x[i].y()) + p.r[i] - 0.0075) < 1e-12) ++on_wall;
  }
  CHECK(on_wall > 100);
  CHECK(run.info.packing_fraction > 0.55);  // sensor, away from the wall's loose layer
  CHECK(run.info.packing_fraction < 0.70);
  CHECK(std::get<double>(*run.info.find("spheres_per_s")) > 0.0);
}
