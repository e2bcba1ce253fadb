// Copyright (c) 2026 the beadpack authors
// SPDX-License-Identifier: MIT
// Another code's packing through the same analysis: the LIGGGHTS 3.8 pour of 800 beads into
// an 18 mm cylinder (tests/data/README.md). Hassan et al. report φ ≈ 0.56 for this vessel
// to bead ratio (their Fig. 5) and, for loose monosized beds, a true (gap 0) coordination of
// 5.6 ± 1.45 and ≈ 6.3 with the 30 µm capillary gap.
#include <catch2/catch.hpp>
#include <filesystem>

#include "analysis/Analysis.hpp"
#include "io/PackingFile.hpp"
#include "support/Files.hpp"

using namespace beadpack;

TEST_CASE("LIGGGHTS 18 mm pour: fractions, coordination and parking in the paper's range",
          "[analysis][validation]") {
  Packing p = read_packing_file(test::files::data_file("liggghts-pour-18mm.dump"), {"L"});
  p.container = Container::cylinder(0.018, 0.065);
  AnalysisSettings settings;  // the paper's Al–NaCl capillary: r_c ≈ 14.8 µm, gap ≈ 29.6 µm
  settings.parking_trials = 4;
  const AnalysisResult a = analyze_packing(p, settings, 1);
  REQUIRE(a.particles == 800);
  // Ranges, not values: one pour of 800 beads; the bounds are the paper's figures ± about
  // two standard errors of a bed this small (measured here: 0.565, 0.614, 6.03, 5.10).
  REQUIRE(a.fractions.global > 0.54);
  REQUIRE(a.fractions.global < 0.60);
  REQUIRE(a.fractions.sensor > a.fractions.global);  // the wall zone packs loosely
  REQUIRE(a.fractions.sensor < 0.66);
  const CountStats& gap = a.coordination.of(0, 0);
  const CountStats& exact = a.coordination_exact.of(0, 0);
  REQUIRE(gap.n > 200);
  REQUIRE(gap.mean > 5.5);
  REQUIRE(gap.mean < 7.0);
  REQUIRE(exact.mean > 4.5);
  REQUIRE(exact.mean < gap.mean);
  // A settled bed is one connected network spanning the sensor, and physical.
  REQUIRE(a.networks[1].first == "L-L");
  REQUIRE(a.networks[1].second.spans);
  REQUIRE(a.networks[1].second.largest_fraction > 0.99);
  REQUIRE(a.parking.violations == 0);
  REQUIRE(a.parking.max_count <= 13);  // Fejes Tóth for equal beads (9 measured)
}
