// Copyright (c) 2026 the beadpack authors
// SPDX-License-Identifier: MIT
#include <catch2/catch.hpp>
#include <cmath>
#include <vector>

#include "core/Errors.hpp"
#include "stats/Summary.hpp"
#include "support/Tolerances.hpp"

using namespace beadpack;
using Catch::Matchers::WithinAbs;
using Catch::Matchers::WithinRel;

TEST_CASE("summarize: mean, sd with divisor n-1, standard error", "[stats]") {
  // {2, 4, 4, 4, 5, 5, 7, 9}: mean 40/8 = 5; squared deviations 9+1+1+1+0+0+4+16 = 32;
  // sample variance 32/7, sd = √(32/7); se = sd/√8.
  const std::vector<double> x{2, 4, 4, 4, 5, 5, 7, 9};
  const stats::Summary s = stats::summarize(x);
  CHECK(s.n == 8);
  CHECK_THAT(s.mean, WithinRel(5.0, tol::round_off));
  CHECK_THAT(s.sd, WithinRel(std::sqrt(32.0 / 7.0), tol::round_off));
  CHECK_THAT(s.se, WithinRel(std::sqrt(32.0 / 7.0) / std::sqrt(8.0), tol::round_off));
  CHECK(s.min == 2.0);
  CHECK(s.max == 9.0);
  CHECK_THAT(s.median, WithinRel(4.5, tol::round_off));
  CHECK(s.ci_low < s.mean);
  CHECK(s.ci_high > s.mean);
  CHECK_THAT(s.mean - s.ci_low, WithinRel(s.ci_high - s.mean, tol::round_off));
}

TEST_CASE("summarize: one value has sd 0 and a degenerate interval / none gives n = 0", "[stats]") {
  const std::vector<double> one{3.5};
  const stats::Summary s = stats::summarize(one);
  CHECK(s.n == 1);
  CHECK(s.sd == 0.0);
  CHECK(s.ci_low == 3.5);
  CHECK(s.ci_high == 3.5);
  const stats::Summary e = stats::summarize(std::vector<double>{});
  CHECK(e.n == 0);
  CHECK_THROWS_AS(stats::mean(std::vector<double>{}), InputError);
  CHECK_THROWS_AS(stats::t_confidence_interval(one), InputError);
  CHECK_THROWS_AS(stats::summarize(one, 1.0), InputError);
}

TEST_CASE("quantiles are order-invariant and bracket the data", "[stats]") {
  const std::vector<double> x{9, 1, 7, 3, 5};
  const std::vector<double> p{0.0, 0.25, 0.5, 0.75, 1.0};
  const std::vector<double> q = stats::quantiles(x, p);
  // Sorted 1 3 5 7 9, positions (n-1)p = 0, 1, 2, 3, 4: exactly the order statistics.
  CHECK(q == std::vector<double>{1, 3, 5, 7, 9});
  CHECK_THROWS_AS(stats::quantile(x, 1.5), InputError);
  CHECK_THROWS_AS(stats::quantile(std::vector<double>{}, 0.5), InputError);
}

TEST_CASE("histogram counts every value once, the maximum in the last bin", "[stats]") {
  const std::vector<double> x{0.0, 0.1, 0.25, 0.5, 0.5, 0.99, 1.0};
  const stats::Histogram h = stats::histogram(x, 0.0, 1.0, 4);
  // Bins [0, .25) [.25, .5) [.5, .75) [.75, 1]: {0, 0.1}, {0.25}, {0.5, 0.5}, {0.99, 1.0}.
  CHECK(h.counts == std::vector<std::size_t>{2, 1, 2, 2});
  CHECK_THAT(h.edge(2), WithinRel(0.5, tol::round_off));
  const stats::Histogram outside = stats::histogram(x, 0.2, 0.6, 2);
  CHECK(outside.counts == std::vector<std::size_t>{1, 2});  // 0.25 | 0.5, 0.5
  const stats::Histogram automatic = stats::histogram(x, 2);
  CHECK(automatic.counts[0] + automatic.counts[1] == x.size());
  const stats::Histogram constant = stats::histogram(std::vector<double>{2.0, 2.0}, 3);
  CHECK(constant.counts == std::vector<std::size_t>{0, 2, 0});
  CHECK_THROWS_AS(stats::histogram(x, 1.0, 1.0, 2), InputError);
  CHECK_THROWS_AS(stats::histogram(x, 0.0, 1.0, 0), InputError);
}
