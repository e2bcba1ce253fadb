// Copyright (c) 2026 the beadpack authors
// SPDX-License-Identifier: MIT
#include <catch2/catch.hpp>
#include <cmath>

#include "core/Rng.hpp"
#include "core/SizeDistribution.hpp"
#include "support/Tolerances.hpp"

using namespace beadpack;

TEST_CASE("streams of one seed are reproducible and independent", "[rng]") {
  Rng a = Rng::stream(42, Stream::Sizes);
  Rng b = Rng::stream(42, Stream::Sizes);
  Rng c = Rng::stream(42, Stream::Positions);
  Rng d = Rng::stream(43, Stream::Sizes);
  int same_c = 0, same_d = 0;
  for (int i = 0; i < 1000; ++i) {
    const auto va = a.next_u64();
    REQUIRE(va == b.next_u64());
    same_c += va == c.next_u64();
    same_d += va == d.next_u64();
  }
  // Two unrelated 64-bit streams agree on a draw with probability 2^-64.
  REQUIRE(same_c == 0);
  REQUIRE(same_d == 0);
}

TEST_CASE("uniform and normal draws have the right moments", "[rng]") {
  Rng rng(7);
  const int n = 200000;
  double su = 0, su2 = 0, sn = 0, sn2 = 0;
  for (int i = 0; i < n; ++i) {
    const double u = rng.uniform();
    REQUIRE(u >= 0.0);
    REQUIRE(u < 1.0);
    su += u;
    su2 += u * u;
    const double z = rng.normal();
    sn += z;
    sn2 += z * z;
  }
  // Standard error of a mean of n draws is sd/sqrt(n): 0.29/447 ≈ 6.5e-4 (uniform), 1/447 ≈
  // 2.2e-3 (normal). Five standard errors make a false failure a < 1e-6 event.
  REQUIRE(std::abs(su / n - 0.5) < 5 * 6.5e-4);
  REQUIRE(std::abs(su2 / n - 1.0 / 3.0) < 5 * 6.7e-4);
  REQUIRE(std::abs(sn / n) < 5 * 2.3e-3);
  REQUIRE(std::abs(sn2 / n - 1.0) < 5 * 3.2e-3);
}

TEST_CASE("below(n) stays in range and hits every value", "[rng]") {
  Rng rng(1);
  int seen[7] = {0};
  for (int i = 0; i < 7000; ++i) {
    const auto k = rng.below(7);
    REQUIRE(k < 7);
    ++seen[k];
  }
  // Expected 1000 each, sd ≈ 29: 800 is 7 sd away.
  for (int k : seen) REQUIRE(k > 800);
}

TEST_CASE("truncated normal diameters stay in [min, max] with the analytic mean volume", "[rng]") {
  const auto d = SizeDistribution::normal(2.25e-3, 0.11e-3, 2.0e-3, 2.5e-3);
  Rng rng(3);
  double sum_d3 = 0.0;
  const int n = 100000;
  for (int i = 0; i < n; ++i) {
    const double x = d.sample(rng);
    REQUIRE(x >= 2.0e-3);
    REQUIRE(x <= 2.5e-3);
    sum_d3 += x * x * x;
  }
  const double mean_volume = M_PI / 6.0 * sum_d3 / n;
  // Relative sd of d³ is ≈ 3·0.11/2.25 ≈ 0.15, so the mean of 1e5 has 5e-4 relative error.
  REQUIRE_THAT(mean_volume, Catch::Matchers::WithinRel(d.mean_volume(), 3e-3));
  const auto u = SizeDistribution::uniform(1.0, 2.0);
  // <d³> of U(1,2) = (2⁴ − 1⁴)/4 = 3.75; a few operations: ~10 ulp
  REQUIRE_THAT(u.mean_volume(), Catch::Matchers::WithinRel(M_PI / 6.0 * 3.75, 10 * tol::few_ulp));
}
