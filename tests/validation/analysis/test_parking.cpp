// Copyright (c) 2026 the beadpack authors
// SPDX-License-Identifier: MIT
// Parking number and the Fejes Tóth bound (issue 6; Hassan et al. §4.2 quote 35 at size
// ratio 3).
#include <catch2/catch.hpp>
#include <cmath>

#include "analysis/Contacts.hpp"
#include "analysis/Parking.hpp"
#include "core/Rng.hpp"
#include "support/Lattices.hpp"
#include "support/Tolerances.hpp"

using namespace beadpack;
using Catch::Matchers::WithinAbs;

TEST_CASE("Fejes Toth bound: 13 for equal spheres, 56 at size ratio 3", "[analysis][validation]") {
  // Equal spheres: θ = 60°, cot²ω ≤ 2, ω ≥ 35.26°, N ≤ 13.4 — the classical bound on the
  // kissing number (12 is the truth).
  REQUIRE(parking_upper_bound(1.0) == 13);
  // Ratio 3: θ = 2 asin(1/4), cos θ = 7/8, cot²ω ≤ 11/4, N ≤ 56.7.
  REQUIRE(parking_upper_bound(3.0) == 56);
  REQUIRE(fejes_toth_bound(std::acos(-0.6)) == 2);  // beyond 120° only antipodes fit
  // Monotone in the size ratio.
  int last = 0;
  for (double q = 1.0; q <= 10.0; q += 0.25) {
    const int b = parking_upper_bound(q);
    REQUIRE(b >= last);
    last = b;
  }
}

TEST_CASE("random parking number at size ratio 3 is about 34 (paper: 35)",
          "[analysis][validation]") {
  const ParkingNumber p = random_parking_number(3.0, 40, 2026);
  // 40 saturated trials: the mean has a standard error of ≈ 0.2; the jamming coverage of
  // random caps (≈ 0.55 of the sphere for caps this small) gives ≈ 34.
  REQUIRE_THAT(p.mean, WithinAbs(34.5, 1.0));  // 200 trials gave 34.6 ± 1.3 (sd)
  REQUIRE(p.sd > 0.0);
  REQUIRE(p.sd < 3.0);
  // Reproducible: the same seed gives the same number.
  REQUIRE(random_parking_number(3.0, 5, 7).mean == random_parking_number(3.0, 5, 7).mean);
  // Saturation means no random set beats the bound.
  REQUIRE(p.mean < parking_upper_bound(3.0));
  // Equal spheres: random parking of 60° caps gives far fewer than the 12 of the kissing
  // configuration.
  const ParkingNumber equal = random_parking_number(1.0, 40, 11);
  REQUIRE(equal.mean > 6.0);
  REQUIRE(equal.mean < 12.0);
}

TEST_CASE("per-particle small-neighbor counts are checked against the bound", "[analysis]") {
  SECTION("a crystal: 8 small neighbors, no violation") {
    const Packing p = test::lattices::periodic_sc_with_centres({4, 4, 4}, 2e-3);
    const Parking k = compute_parking(p, find_contacts(p, 0.0), 2, 1);
    REQUIRE_THAT(k.size_ratio,
                 Catch::Matchers::WithinRel(1.0 / (std::sqrt(3.0) - 1.0), tol::round_off));
    REQUIRE(k.max_count == 8);
    REQUIRE(k.violations == 0);
    REQUIRE(k.checked == 64);
  }
  SECTION("an unphysical cluster: 70 overlapping small spheres on one large one") {
    Packing p;
    p.container = Container::box(Vec3(1, 1, 1));
    p.species_names = {"L", "S"};
    p.add(Vec3(0.5, 0.5, 0.5), 0.075, 0);
    Rng rng(3);
    for (int k = 0; k < 70; ++k) {
      const double z = rng.uniform(-1, 1), phi = rng.uniform(0, 6.283185307179586);
      const double s = std::sqrt(1 - z * z);
      p.add(Vec3(0.5, 0.5, 0.5) + 0.1 * Vec3(s * std::cos(phi), s * std::sin(phi), z), 0.025, 1);
    }
    const Parking k = compute_parking(p, find_contacts(p, 0.0), 1, 1);
    REQUIRE(k.max_count == 70);
    REQUIRE(k.violations == 1);
  }
}
