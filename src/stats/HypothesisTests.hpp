// Copyright (c) 2026 the beadpack authors
// SPDX-License-Identifier: MIT
//
// Two-sample tests used by compare and regress.
//   Welch, B. L. (1947) "The generalization of Student's problem when several different
//     population variances are involved", Biometrika 34, 28–35. doi:10.1093/biomet/34.1-2.28
//   Kolmogorov–Smirnov two-sample test: Smirnov (1939); exact null distribution by the
//     lattice-path count of Hodges (1958) "The significance probability of the Smirnov
//     two-sample test", Ark. Mat. 3, 469–486. doi:10.1007/BF02589501; large-sample form
//     with Stephens' (1970) correction, J. R. Stat. Soc. B 32, 115–122.
#pragma once

#include <cstddef>
#include <span>

namespace beadpack::stats {

/// Two samples whose sds are both below this fraction of their means' magnitude are treated
/// as constants: their t statistic is undefined, and "same constant" (relative difference at
/// most `constant_rel_tol`) gives p = 1, a different constant p = 0.
inline constexpr double constant_rel_tol = 1e-9;

/// Result of Welch's unequal-variance t-test of mean(x) = mean(y), two-sided.
struct WelchResult {
  double difference = 0.0;  ///< mean(x) − mean(y)
  double se = 0.0;          ///< √(s_x²/n_x + s_y²/n_y)
  double t = 0.0;           ///< difference / se (±inf when both samples are constant and differ)
  double df = 0.0;          ///< Welch–Satterthwaite degrees of freedom
  double p = 1.0;           ///< two-sided p-value 2·P(T_df > |t|)
  bool constant = false;    ///< both samples constant: p is 0 or 1 by `constant_rel_tol`
};

/// Welch's test from summary statistics (n >= 2 on both sides; sd >= 0).
WelchResult welch_test(std::size_t n_x, double mean_x, double sd_x, std::size_t n_y, double mean_y,
                       double sd_y);
/// Welch's test of two samples (each of at least 2 values).
WelchResult welch_test(std::span<const double> x, std::span<const double> y);

/// Whether one new value `x` comes from the population of a reference sample (n >= 2, mean,
/// sd): t = (x − mean)/(sd·√(1 + 1/n)) with n − 1 degrees of freedom (the t prediction
/// interval), two-sided. This is Welch's test when the new side has a single value.
WelchResult prediction_test(std::size_t n, double mean, double sd, double x);

/// Result of the two-sample Kolmogorov–Smirnov test, two-sided.
struct KsResult {
  double d = 0.0;     ///< sup |F_x − F_y| over the pooled values
  double p = 1.0;     ///< P(D >= d) under the null of one continuous distribution
  bool exact = true;  ///< exact lattice-path p-value (else the asymptotic one)
};

/// Two-sample KS test (each sample at least 1 value). Exact p-value while n_x·n_y <=
/// `ks_exact_limit`, else Kolmogorov's limit with Stephens' correction. Ties are allowed:
/// D is evaluated between distinct values, and the continuous null then gives a
/// conservative p-value (too large, never too small).
KsResult ks_test(std::span<const double> x, std::span<const double> y);
inline constexpr std::size_t ks_exact_limit = 10'000'000;

/// P(D_{n,m} >= k/(n·m)) exactly for continuous data: the share of the C(n+m, n) monotone
/// lattice paths from (0,0) to (n,m) that reach |i·m − j·n| >= k (n, m >= 1).
double ks_exact_p(std::size_t n, std::size_t m, std::size_t k);

/// Kolmogorov's limiting tail Q(λ) = 2 Σ_{j>=1} (−1)^{j−1} exp(−2 j² λ²) (= 1 for λ <= 0).
double kolmogorov_q(double lambda);

}  // namespace beadpack::stats
