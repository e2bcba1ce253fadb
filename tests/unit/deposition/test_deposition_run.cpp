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
#include "packers/deposition/SensorFraction.hpp"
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

TEST_CASE("the sensor fraction of a simple cubic lattice is pi/6", "[deposition]") {
  // Spacing d = 1 mm, 10 × 10 per layer in a box periodic in x, y; 20 layers: bed top 20 d,
  // sensor [2 d, 18 d] (insets 2 and 2 largest diameters) holds 16 whole layers of cells, so
  // its solid fraction is that of the lattice, π/6, whatever the cut through the spheres.
  Packing p;
  const double d = 1e-3;
  p.container = Container::box(Vec3(10 * d, 10 * d, 40 * d), {true, true, false});
  p.species_names = {"L"};
  for (int k = 0; k < 20; ++k)
    for (int j = 0; j < 10; ++j)
      for (int i = 0; i < 10; ++i)
        p.add(Vec3((i + 0.5) * d, (j + 0.5) * d, (k + 0.5) * d), 0.5 * d, 0);
  AnalysisSettings::SensorInset inset;
  inset.wall = 1.0;
  inset.base = 2.0;
  inset.top = 2.0;
  const SensorFraction f = sensor_fraction(p, inset);
  CHECK_FALSE(f.global);
  CHECK_THAT(f.bed_top, WithinAbs(20 * d, tol::round_off * d));
  CHECK_THAT(f.phi, WithinAbs(std::numbers::pi / 6, tol::round_off));
}

TEST_CASE("deposition refuses scenes it cannot pack, naming the key", "[deposition]") {
  SilentProgress quiet;
  Scene s = mono_box(10, Vec3(0.01, 0.01, 0.05), {true, true, false});
  s.deposition.trials = 0;
  REQUIRE_THROWS_WITH(run_deposition(s, 1, quiet), Catch::Contains("deposition.trials"));
  s = mono_box(10, Vec3(0.01, 0.01, 0.05), {true, true, true});
  REQUIRE_THROWS_WITH(run_deposition(s, 1, quiet), Catch::Contains("periodic"));
  s = mono_box(10, Vec3(0.0025, 0.01, 0.05), {true, true, false});  // periodic side < 3 d
  REQUIRE_THROWS_AS(run_deposition(s, 1, quiet), InputError);
  s = mono_box(10, Vec3(0.01, 0.01, 0.05), {false, false, false});
  s.container = Container::cylinder(0.9e-3, 0.05);  // narrower than a bead
  REQUIRE_THROWS_WITH(run_deposition(s, 1, quiet), Catch::Contains("container.diameter"));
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
