// Copyright (c) 2026 the beadpack authors
// SPDX-License-Identifier: MIT
//
// Welch and Kolmogorov–Smirnov p-values against values worked by hand. The oracle is the
// arithmetic in the comments (closed forms of Student's t CDF for small integer degrees of
// freedom, and lattice-path counts for KS); GSL is only the implementation under test.
#include <catch2/catch.hpp>
#include <cmath>
#include <vector>

#include "stats/HypothesisTests.hpp"
#include "support/Tolerances.hpp"

using namespace beadpack;
using Catch::Matchers::WithinAbs;
using Catch::Matchers::WithinRel;

// GSL's t CDF is accurate to ~1e-12 relative here; the hand values carry every digit of a
// closed form evaluated in double, so 1e-9 separates a wrong formula from round-off.
constexpr double p_tol = 1e-9;

TEST_CASE("Welch by hand: equal variances, n = 2 each, df = 2", "[stats][validation]") {
  // x = {0, 2}: mean 1, s² = ((−1)² + 1²)/1 = 2.   y = {3, 5}: mean 4, s² = 2.
  // se² = 2/2 + 2/2 = 2, t = (1 − 4)/√2 = −3/√2.
  // df = (1 + 1)² / (1²/1 + 1²/1) = 4/2 = 2.
  // For ν = 2, P(|T| > t) = 1 − t/√(t² + 2); t² = 9/2, t² + 2 = 13/2, so
  // t/√(t² + 2) = (3/√2)/(√13/√2) = 3/√13 and p = 1 − 3/√13 = 0.16794970566...
  const auto r = stats::welch_test(std::vector<double>{0, 2}, std::vector<double>{3, 5});
  CHECK_THAT(r.t, WithinRel(-3.0 / std::sqrt(2.0), tol::round_off));
  CHECK_THAT(r.df, WithinRel(2.0, tol::round_off));
  CHECK_THAT(r.p, WithinRel(1.0 - 3.0 / std::sqrt(13.0), p_tol));
}

TEST_CASE("Welch by hand: equal variances, n = 3 each, df = 4", "[stats][validation]") {
  // x = {1, 2, 3}: mean 2, s² = (1 + 0 + 1)/2 = 1.   y = {4, 5, 6}: mean 5, s² = 1.
  // se² = 1/3 + 1/3 = 2/3, t = −3/√(2/3) = −3.6742346...; t² = 27/2.
  // df = (2/3)² / ((1/3)²/2 + (1/3)²/2) = (4/9)/(1/9) = 4.
  // For ν = 4, with x = t/√(t² + 4): F(t) = 1/2 + x(3 − x²)/4, so the two-sided
  // p = 1 − x(3 − x²)/2. Here x² = (27/2)/(35/2) = 27/35, x = √(27/35) = 0.87831...,
  // 3 − x² = 78/35, p = 1 − √(27/35)·39/35 = 0.0213116411...
  const auto r = stats::welch_test(std::vector<double>{1, 2, 3}, std::vector<double>{4, 5, 6});
  CHECK_THAT(r.t, WithinRel(-3.0 / std::sqrt(2.0 / 3.0), tol::round_off));
  CHECK_THAT(r.df, WithinRel(4.0, tol::round_off));
  CHECK_THAT(r.p, WithinRel(1.0 - std::sqrt(27.0 / 35.0) * 39.0 / 35.0, p_tol));
}

TEST_CASE("Welch by hand: unequal variances and sizes, df = 5", "[stats][validation]") {
  // x = {0, 2}: n 2, mean 1, s² = 2, s²/n = 1.
  // y = {4, 8, 10, 12, 16}: n 5, mean 10, squared deviations 36 + 4 + 0 + 4 + 36 = 80,
  //   s² = 80/4 = 20, s²/n = 4.
  // se² = 1 + 4 = 5, t = (1 − 10)/√5 = −9/√5.
  // df = (1 + 4)² / (1²/1 + 4²/4) = 25/5 = 5.
  // For ν = 5, with θ = atan(|t|/√5) = atan(9/5): P(|T| < t) =
  //   (2/π)[θ + sinθ cosθ (1 + (2/3) cos²θ)]. tan θ = 1.8, cos²θ = 1/(1 + 3.24) = 1/4.24,
  //   sinθ cosθ = tanθ cos²θ = 1.8/4.24, so p = 1 − (2/π)[atan 1.8 + (1.8/4.24)(1 +
  //   (2/3)/4.24)] = 0.0100716236...
  const auto r =
      stats::welch_test(std::vector<double>{0, 2}, std::vector<double>{4, 8, 10, 12, 16});
  CHECK_THAT(r.t, WithinRel(-9.0 / std::sqrt(5.0), tol::round_off));
  CHECK_THAT(r.df, WithinRel(5.0, tol::round_off));
  const double pi = std::acos(-1.0);
  const double theta = std::atan(1.8);
  const double hand = 1.0 - 2.0 / pi * (theta + 1.8 / 4.24 * (1.0 + (2.0 / 3.0) / 4.24));
  CHECK_THAT(hand, WithinRel(0.0100716236, tol::printed_digits(9)));  // the digits above
  CHECK_THAT(r.p, WithinRel(hand, p_tol));
}

TEST_CASE("Welch by hand: one constant side, df = 1 (Cauchy)", "[stats][validation]") {
  // Summary form, n = 2 on both sides, sd_y = 0: vy = 0, so df = vx²/(vx²/1) = 1, se = √vx.
  // x: n 2, mean 0, sd √2 → vx = 2/2 = 1; y: n 2, mean 1, sd 0. t = −1/1 = −1, ν = 1:
  // P(|T| > 1) = 1 − (2/π)·atan(1) = 1 − 1/2 = 0.5 exactly.
  const auto r = stats::welch_test(2, 0.0, std::sqrt(2.0), 2, 1.0, 0.0);
  CHECK_THAT(r.df, WithinRel(1.0, tol::round_off));
  CHECK_THAT(r.p, WithinRel(0.5, p_tol));
}

TEST_CASE("KS by hand: fully separated samples", "[stats][validation]") {
  // {1, 2, 3} vs {4, 5, 6}: D = 1. Of the C(6, 3) = 20 orders of the pooled sample only
  // "xxxyyy" and "yyyxxx" reach D = 1, so p = 2/20 = 0.1.
  const auto r = stats::ks_test(std::vector<double>{1, 2, 3}, std::vector<double>{4, 5, 6});
  CHECK_THAT(r.d, WithinRel(1.0, tol::round_off));
  CHECK(r.exact);
  CHECK_THAT(r.p, WithinRel(0.1, p_tol));
  // Unequal sizes {1, 2, 3} vs {4, ..., 8}: again 2 orders of C(8, 3) = 56: p = 1/28.
  const auto u = stats::ks_test(std::vector<double>{1, 2, 3}, std::vector<double>{4, 5, 6, 7, 8});
  CHECK_THAT(u.p, WithinRel(2.0 / 56.0, p_tol));
}

TEST_CASE("KS by hand: n = m, the reflection formula", "[stats][validation]") {
  // For n = m, P(D >= k/n) = 2 Σ_{j>=1} (−1)^{j+1} C(2n, n − jk) / C(2n, n)
  // (Gnedenko & Korolyuk 1951, by the reflection principle).
  // x = {1, 2, 4}, y = {3, 5, 6}: ECDFs after 1: (1/3, 0); 2: (2/3, 0); 3: (2/3, 1/3);
  //   4: (1, 1/3); 5: (1, 2/3); 6: (1, 1) → D = 2/3, k = 2, n = 3:
  //   p = 2·[C(6, 1) − C(6, −1)]/C(6, 3) = 2·6/20 = 0.6.
  const auto r = stats::ks_test(std::vector<double>{1, 2, 4}, std::vector<double>{3, 5, 6});
  CHECK_THAT(r.d, WithinRel(2.0 / 3.0, tol::round_off));
  CHECK_THAT(r.p, WithinRel(0.6, p_tol));
  // n = 5: x = {1, 2, 3, 6, 8}, y = {4, 5, 7, 9, 10}: after 3 the ECDFs are (3/5, 0) and
  //   never differ by more (at 6: 4/5 − 2/5; at 8: 5/5 − 3/5), so D = 3/5, k = 3:
  //   p = 2·[C(10, 2) − C(10, −1)]/C(10, 5) = 2·45/252 = 0.357142857...
  const auto f =
      stats::ks_test(std::vector<double>{1, 2, 3, 6, 8}, std::vector<double>{4, 5, 7, 9, 10});
  CHECK_THAT(f.d, WithinRel(0.6, tol::round_off));
  CHECK_THAT(f.p, WithinRel(90.0 / 252.0, p_tol));
  // n = 5, k = 2 (D = 2/5): 2·[C(10, 3) − C(10, 1) + C(10, −1)]/252 = 2·(120 − 10)/252.
  CHECK_THAT(stats::ks_exact_p(5, 5, 2 * 5), WithinRel(220.0 / 252.0, p_tol));
}

TEST_CASE("KS by hand: n = 2, m = 3, every order enumerated", "[stats][validation]") {
  // The C(5, 2) = 10 orders (a = x, b = y) and D = max |i/2 − j/3| along each:
  //   aabbb 1, ababb 2/3, abbab 1/2, abbba 1/2, baabb 2/3,
  //   babab 1/3, babba 1/2, bbaab 2/3, bbaba 2/3, bbbaa 1.
  // P(D >= 2/3) = 6/10; P(D >= 1/2) = 9/10; P(D >= 1) = 2/10.
  // x = {1, 3}, y = {2, 4, 5} is the order "ababb": D = 2/3, p = 0.6.
  const auto r = stats::ks_test(std::vector<double>{1, 3}, std::vector<double>{2, 4, 5});
  CHECK_THAT(r.d, WithinRel(2.0 / 3.0, tol::round_off));
  CHECK_THAT(r.p, WithinRel(0.6, p_tol));
  // In units of 1/(n·m) = 1/6: D = 1/2 is k = 3, D = 1 is k = 6.
  CHECK_THAT(stats::ks_exact_p(2, 3, 3), WithinRel(0.9, p_tol));
  CHECK_THAT(stats::ks_exact_p(2, 3, 6), WithinRel(0.2, p_tol));
}

TEST_CASE("Kolmogorov's limit against its published critical values", "[stats][validation]") {
  // Smirnov (1948) table / Massey (1951): Q(1.3581) = 0.05, Q(1.6276) = 0.01,
  // Q(1.2238) = 0.10; the series terms to 4 digits: Q(1) = 2(e^−2 − e^−8 + e^−18) = 0.26999.
  CHECK_THAT(stats::kolmogorov_q(1.3581), WithinAbs(0.05, 5e-5));
  CHECK_THAT(stats::kolmogorov_q(1.6276), WithinAbs(0.01, 5e-6));
  CHECK_THAT(stats::kolmogorov_q(1.2238), WithinAbs(0.10, 5e-5));
  const double q1 = 2.0 * (std::exp(-2.0) - std::exp(-8.0) + std::exp(-18.0) - std::exp(-32.0));
  CHECK_THAT(stats::kolmogorov_q(1.0), WithinRel(q1, tol::round_off));
  CHECK_THAT(stats::kolmogorov_q(0.5),
             WithinRel(0.9639452436, tol::printed_digits(10)));  // K(0.5) = 0.0360547564
  CHECK(stats::kolmogorov_q(0.0) == 1.0);
}
