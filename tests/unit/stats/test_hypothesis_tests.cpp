// Copyright (c) 2026 the beadpack authors
// SPDX-License-Identifier: MIT
#include <catch2/catch.hpp>
#include <cmath>
#include <vector>

#include "core/Errors.hpp"
#include "core/Rng.hpp"
#include "stats/HypothesisTests.hpp"
#include "support/Tolerances.hpp"

using namespace beadpack;
using Catch::Matchers::WithinAbs;
using Catch::Matchers::WithinRel;

TEST_CASE("Welch: symmetric in its samples, shift-invariant, p in [0, 1]", "[stats]") {
  const std::vector<double> a{1.0, 2.5, 3.0, 4.5};
  const std::vector<double> b{2.0, 4.0, 6.5, 7.0, 9.0};
  const auto ab = stats::welch_test(a, b);
  const auto ba = stats::welch_test(b, a);
  CHECK_THAT(ab.t, WithinRel(-ba.t, tol::round_off));
  CHECK_THAT(ab.df, WithinRel(ba.df, tol::round_off));
  CHECK_THAT(ab.p, WithinRel(ba.p, tol::round_off));
  CHECK(ab.p > 0.0);
  CHECK(ab.p < 1.0);
  // df lies between min(n)−1 and n_x + n_y − 2 (Welch–Satterthwaite bounds).
  CHECK(ab.df >= 3.0);
  CHECK(ab.df <= 7.0);
  std::vector<double> a2 = a, b2 = b;
  for (auto& v : a2) v += 100.0;
  for (auto& v : b2) v += 100.0;
  // Shifting both by 100 changes the means' round-off only (values are O(100)).
  CHECK_THAT(stats::welch_test(a2, b2).p, WithinRel(ab.p, tol::accumulated));
}

TEST_CASE("Welch: identical samples give p = 1 / constants compare exactly", "[stats]") {
  const std::vector<double> a{1.0, 2.0, 3.0};
  CHECK_THAT(stats::welch_test(a, a).p, WithinRel(1.0, tol::round_off));
  const std::vector<double> c1{5.0, 5.0, 5.0};
  const std::vector<double> c2{6.0, 6.0};
  const auto same = stats::welch_test(c1, c1);
  CHECK(same.constant);
  CHECK(same.p == 1.0);
  const auto differ = stats::welch_test(c1, c2);
  CHECK(differ.constant);
  CHECK(differ.p == 0.0);
  CHECK(std::isinf(differ.t));
  CHECK_THROWS_AS(stats::welch_test(std::vector<double>{1.0}, a), InputError);
}

TEST_CASE("prediction test: a value at the reference mean has p = 1", "[stats]") {
  const auto r = stats::prediction_test(5, 10.0, 2.0, 10.0);
  CHECK_THAT(r.p, WithinRel(1.0, tol::round_off));
  CHECK(r.df == 4.0);
  // One reference sd away: t = 1/√(1 + 1/5) = 0.9129, a large p.
  const auto near = stats::prediction_test(5, 10.0, 2.0, 12.0);
  CHECK_THAT(near.t, WithinRel(1.0 / std::sqrt(1.2), tol::round_off));
  CHECK(near.p > 0.3);
  CHECK_THROWS_AS(stats::prediction_test(1, 10.0, 0.0, 10.0), InputError);
}

TEST_CASE("KS: D is symmetric and tie-aware / p = 1 for identical samples", "[stats]") {
  const std::vector<double> a{1, 2, 2, 3};
  const auto same = stats::ks_test(a, a);
  CHECK(same.d == 0.0);
  CHECK(same.p == 1.0);
  // A tie across samples must not create a step: {1, 2} vs {2, 3}: after 1, F = (1/2, 0);
  // after both 2s, F = (1, 1/2); D = 1/2, not 1.
  const auto tied = stats::ks_test(std::vector<double>{1, 2}, std::vector<double>{2, 3});
  CHECK_THAT(tied.d, WithinRel(0.5, tol::round_off));
  const std::vector<double> b{0.5, 2.5, 4, 5, 6};
  CHECK(stats::ks_test(a, b).d == stats::ks_test(b, a).d);
  CHECK_THAT(stats::ks_test(a, b).p, WithinRel(stats::ks_test(b, a).p, tol::round_off));
  CHECK_THROWS_AS(stats::ks_test(a, std::vector<double>{}), InputError);
}

TEST_CASE("KS exact p: total probability and monotone in D", "[stats]") {
  // P(D >= 0) = 1, and P(D >= d) falls as d grows.
  CHECK(stats::ks_exact_p(4, 6, 0) == 1.0);
  double previous = 1.0;
  for (std::size_t k = 1; k <= 24; ++k) {
    const double p = stats::ks_exact_p(4, 6, k);
    CHECK(p <= previous + tol::round_off);
    previous = p;
  }
  // D = 1 (k = n·m) happens only for the two fully separated orders: 2/C(10, 4) = 2/210.
  CHECK_THAT(stats::ks_exact_p(4, 6, 24), WithinRel(2.0 / 210.0, tol::geometry));
}

TEST_CASE("KS: large samples switch to the asymptotic p, which agrees with the exact one",
          "[stats]") {
  // n = m = 200 (n·m = 4e4, exact) against the Stephens-corrected limit. D only takes the
  // values k/200, and the exact P(D >= 0.15) includes the atom at 0.15, which the continuous
  // limit spreads over [0.15 − 1/200, 0.15]: so the exact value must lie between the limit
  // at D and at the half-step D − 1/400 (0.0197 <= 0.0221 <= 0.0230).
  const std::size_t n = 200;
  const std::size_t k = 30 * n;  // D = k/(n·n) = 30/200 = 0.15
  const double exact = stats::ks_exact_p(n, n, k);
  const double ne = n / 2.0;
  const double c = std::sqrt(ne) + 0.12 + 0.11 / std::sqrt(ne);
  CHECK(stats::kolmogorov_q(c * 0.15) <= exact);
  CHECK(exact <= stats::kolmogorov_q(c * (0.15 - 1.0 / 400.0)));
  Rng rng = Rng::stream(11, Stream::Bootstrap);
  std::vector<double> x(5000), y(4000);
  for (auto& v : x) v = rng.normal();
  for (auto& v : y) v = rng.normal();
  const auto r = stats::ks_test(x, y);  // n·m = 2e7 > ks_exact_limit
  CHECK_FALSE(r.exact);
  CHECK(r.p > 0.0);
  CHECK(r.p <= 1.0);
}
