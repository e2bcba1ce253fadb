// Copyright (c) 2026 the beadpack authors
// SPDX-License-Identifier: MIT
#include <catch2/catch.hpp>
#include <vector>

#include "core/Errors.hpp"
#include "stats/Bootstrap.hpp"
#include "stats/Summary.hpp"

using namespace beadpack;

TEST_CASE("bootstrap: one seed gives one interval / another seed another", "[stats]") {
  const std::vector<double> x{1.2, 3.4, 2.2, 5.1, 4.4, 0.7, 2.9, 3.3};
  stats::BootstrapOptions o;
  o.resamples = 500;
  o.seed = 42;
  const auto a = stats::bootstrap_mean_ci(x, o);
  const auto b = stats::bootstrap_mean_ci(x, o);
  CHECK(a.low == b.low);
  CHECK(a.high == b.high);
  o.seed = 43;
  const auto c = stats::bootstrap_mean_ci(x, o);
  CHECK((c.low != a.low || c.high != a.high));
  // Every resampled mean lies within [min x, max x], hence so does the interval.
  CHECK(a.low >= 0.7);
  CHECK(a.high <= 5.1);
  CHECK(a.low < stats::mean(x));
  CHECK(a.high > stats::mean(x));
}

TEST_CASE("bootstrap: a constant sample has a zero-width interval / bad options refused",
          "[stats]") {
  const std::vector<double> x{2.0, 2.0, 2.0};
  const auto i = stats::bootstrap_mean_ci(x);
  CHECK(i.low == 2.0);
  CHECK(i.high == 2.0);
  stats::BootstrapOptions o;
  o.level = 1.5;
  CHECK_THROWS_AS(stats::bootstrap_mean_ci(x, o), InputError);
  o = {};
  o.resamples = 1;
  CHECK_THROWS_AS(stats::bootstrap_mean_ci(x, o), InputError);
  CHECK_THROWS_AS(stats::bootstrap_mean_ci(std::vector<double>{}), InputError);
}

TEST_CASE("bootstrap of another statistic: the median", "[stats]") {
  const std::vector<double> x{1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 1000};
  const auto i =
      stats::bootstrap_ci(x, [](std::span<const double> s) { return stats::quantile(s, 0.5); });
  // A resample's median is 1000 only when 6 of its 11 draws are the outlier (probability
  // ~2e-4, far beyond the 97.5 % quantile), so the median's interval stays within 1..10,
  // while the mean's is dragged past 10 by the outlier.
  CHECK(i.low >= 1.0);
  CHECK(i.high <= 10.0);
  CHECK(stats::bootstrap_mean_ci(x).high > 10.0);
}
