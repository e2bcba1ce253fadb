// Copyright (c) 2026 the beadpack authors
// SPDX-License-Identifier: MIT
#include <catch2/catch.hpp>
#include <cmath>

#include "core/Errors.hpp"
#include "core/Invariants.hpp"
#include "support/Tolerances.hpp"

using namespace beadpack;

TEST_CASE("find_overlaps reports exactly the overlapping pairs, with periodic images", "[core]") {
  Packing p;
  p.container = Container::box(Vec3(1, 1, 1), {true, false, false});
  p.species_names = {"A"};
  p.add(Vec3(0.05, 0.5, 0.5), 0.1, 0);   // overlaps the next across the periodic x side
  p.add(Vec3(0.90, 0.5, 0.5), 0.1, 0);   // distance 0.15 through the side: depth 0.05
  p.add(Vec3(0.50, 0.5, 0.5), 0.1, 0);   // clear of both
  p.add(Vec3(0.50, 0.5, 0.70), 0.1, 0);  // touching the previous (overlap 4e-17: round-off)
  const auto found = find_overlaps(p, tol::hard_overlap_rel);
  REQUIRE(found.size() == 1);
  CHECK(found[0].i == 0);
  CHECK(found[0].j == 1);
  CHECK_THAT(found[0].depth, Catch::Matchers::WithinAbs(0.05, tol::round_off));
  CHECK_THAT(found[0].relative, Catch::Matchers::WithinAbs(0.25, tol::round_off));
  CHECK(find_overlaps(p, 0.3).empty());
}

TEST_CASE("check_packing refuses non-finite, non-positive and outside spheres", "[core]") {
  Packing p;
  p.container = Container::cylinder(0.01, 0.05);
  p.species_names = {"L"};
  p.add(Vec3(0, 0, 0.002), 0.001, 0);
  REQUIRE(packing_problems(p).empty());
  // A soft sphere poking into the wall by 1% of its radius is a valid packing.
  p.add(Vec3(0.00401, 0, 0.002), 0.001, 0);
  REQUIRE(packing_problems(p).empty());
  auto bad = p;
  bad.r[0] = -1.0;
  REQUIRE_THROWS_AS(check_packing(bad), InputError);
  bad = p;
  bad.x[0].x() = std::nan("");
  REQUIRE(packing_problems(bad).size() == 1);
  bad = p;
  bad.x[0] = Vec3(0.006, 0, 0.002);  // centre outside the 5 mm radius
  REQUIRE(packing_problems(bad).size() == 1);
  bad = p;
  bad.x[0] = Vec3(0.0045, 0, 0.002);  // inside, but through the wall by half its radius
  REQUIRE(packing_problems(bad).size() == 1);
}
