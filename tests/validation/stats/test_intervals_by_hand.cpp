// Copyright (c) 2026 the beadpack authors
// SPDX-License-Identifier: MIT
//
// Confidence intervals and quantiles against hand examples, and the coverage of the
// bootstrap interval on a known distribution.
#include <catch2/catch.hpp>
#include <cmath>
#include <vector>

#include "core/Rng.hpp"
#include "stats/Bootstrap.hpp"
#include "stats/Summary.hpp"
#include "support/Tolerances.hpp"

using namespace beadpack;
using Catch::Matchers::WithinAbs;
using Catch::Matchers::WithinRel;

TEST_CASE("t-based 95% CI by hand", "[stats][validation]") {
  // {1, 2, 3, 4, 5}: mean 3, s² = (4 + 1 + 0 + 1 + 4)/4 = 2.5, se = √(2.5/5) = √0.5.
  // t_{0.975, 4} = 2.776445105 (Student's table, e.g. Abramowitz & Stegun 26.10), so the
  // half width is 2.776445105·0.7071067812 = 1.963243161 and the interval
  // [1.036756839, 4.963243161]. The table gives 10 digits: 1e-9 relative.
  const std::vector<double> x{1, 2, 3, 4, 5};
  const auto ci = stats::t_confidence_interval(x, 0.95);
  CHECK_THAT(ci.low, WithinRel(3.0 - 2.776445105 * std::sqrt(0.5), tol::printed_digits(10)));
  CHECK_THAT(ci.high, WithinRel(3.0 + 2.776445105 * std::sqrt(0.5), tol::printed_digits(10)));
  // 99%, n = 2: {0, 2}: mean 1, s = √2, se = 1; t_{0.995, 1} = tan(π(0.995 − 1/2)) =
  // 63.65674116 (Cauchy quantile, exact), interval 1 ± 63.65674116.
  const std::vector<double> two{0, 2};
  const double t1 = std::tan(std::acos(-1.0) * 0.495);
  const auto wide = stats::t_confidence_interval(two, 0.99);
  CHECK_THAT(wide.high, WithinRel(1.0 + t1, tol::two_paths));
  CHECK_THAT(wide.low, WithinRel(1.0 - t1, tol::two_paths));
  const auto s = stats::summarize(x);
  CHECK_THAT(s.ci_low, WithinRel(ci.low, tol::round_off));
}

TEST_CASE("quantiles by hand: type 7 interpolation", "[stats][validation]") {
  // {1, 2, 3, 4}: position h = (n − 1)p = 3p; value x_⌊h⌋ + (h − ⌊h⌋)(x_⌊h⌋+1 − x_⌊h⌋).
  //   p = 0.25: h = 0.75 → 1 + 0.75·1 = 1.75;  p = 0.5: h = 1.5 → 2.5;
  //   p = 0.9: h = 2.7 → 3 + 0.7 = 3.7;  p = 1: 4.
  const std::vector<double> x{4, 1, 3, 2};
  CHECK_THAT(stats::quantile(x, 0.25), WithinRel(1.75, tol::round_off));
  CHECK_THAT(stats::quantile(x, 0.5), WithinRel(2.5, tol::round_off));
  CHECK_THAT(stats::quantile(x, 0.9), WithinRel(3.7, tol::round_off));
  CHECK(stats::quantile(x, 1.0) == 4.0);
  // {10, 20, 40}: p = 0.6: h = 1.2 → 20 + 0.2·20 = 24.
  CHECK_THAT(stats::quantile(std::vector<double>{40, 10, 20}, 0.6),
             WithinRel(24.0, tol::round_off));
}

TEST_CASE("bootstrap CI covers a known mean about 95% of the time", "[stats][validation]") {
  // 400 samples of n = 30 from N(10, 2²) (core's Rng, fixed seed), a 95% percentile
  // interval from 1000 resamples each. The percentile interval slightly under-covers at
  // n = 30 (its width uses the divisor n, not n − 1; expected ≈ 0.94). With 400 trials the
  // binomial sd of the coverage is √(0.94·0.06/400) = 0.012, so [0.90, 0.98] is ±3 sd.
  Rng data = Rng::stream(2026, Stream::Positions);
  const int trials = 400;
  int covered = 0;
  double width_ratio = 0.0;
  std::vector<double> x(30);
  for (int trial = 0; trial < trials; ++trial) {
    for (auto& v : x) v = 10.0 + 2.0 * data.normal();
    stats::BootstrapOptions o;
    o.resamples = 1000;
    o.seed = 99;
    o.index = static_cast<std::uint64_t>(trial);
    const auto ci = stats::bootstrap_mean_ci(x, o);
    if (ci.low <= 10.0 && 10.0 <= ci.high) ++covered;
    const auto t = stats::t_confidence_interval(x, 0.95);
    width_ratio += (ci.high - ci.low) / (t.high - t.low);
  }
  const double coverage = static_cast<double>(covered) / trials;
  CHECK(coverage >= 0.90);
  CHECK(coverage <= 0.98);
  // For normal data the percentile interval is about as wide as the t interval: its ratio
  // is z_0.975·√((n−1)/n)/t_{0.975,29} = 1.96·0.983/2.045 = 0.942 (±1 % by resampling).
  CHECK_THAT(width_ratio / trials, WithinAbs(0.942, 0.02));
}
