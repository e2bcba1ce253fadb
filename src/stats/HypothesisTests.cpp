// Copyright (c) 2026 the beadpack authors
// SPDX-License-Identifier: MIT
//
// Welch (1947) doi:10.1093/biomet/34.1-2.28; Hodges (1958) doi:10.1007/BF02589501 (exact
// two-sample Kolmogorov–Smirnov p-value by counting lattice paths); Stephens (1970).
#include "stats/HypothesisTests.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <string>
#include <vector>

#include "core/Errors.hpp"
#include "stats/Gsl.hpp"

namespace beadpack::stats {

namespace {

bool same_constant(double a, double b) {
  return std::abs(a - b) <= constant_rel_tol * std::max(std::abs(a), std::abs(b));
}

WelchResult constant_result(double difference, double mean_x, double mean_y, double df) {
  WelchResult r;
  r.difference = difference;
  r.df = df;
  r.constant = true;
  if (same_constant(mean_x, mean_y)) {
    r.t = 0.0;
    r.p = 1.0;
  } else {
    r.t = difference > 0 ? std::numeric_limits<double>::infinity()
                         : -std::numeric_limits<double>::infinity();
    r.p = 0.0;
  }
  return r;
}

double two_sided_p(double t, double df) {
  return std::min(1.0, 2.0 * gsl::t_upper_tail(std::abs(t), df));
}

// log C(a, b) through lgamma: exact enough (relative ~1e-13) for the path weights below.
double log_choose(double a, double b) {
  return std::lgamma(a + 1.0) - std::lgamma(b + 1.0) - std::lgamma(a - b + 1.0);
}

}  // namespace

WelchResult welch_test(std::size_t n_x, double mean_x, double sd_x, std::size_t n_y, double mean_y,
                       double sd_y) {
  if (n_x < 2 || n_y < 2) {
    throw InputError("Welch's test needs at least 2 values on each side, got " +
                     std::to_string(n_x) + " and " + std::to_string(n_y));
  }
  if (!(sd_x >= 0.0) || !(sd_y >= 0.0)) {
    throw InputError("Welch's test: a standard deviation is negative or not a number");
  }
  const double vx = sd_x * sd_x / static_cast<double>(n_x);
  const double vy = sd_y * sd_y / static_cast<double>(n_y);
  const double difference = mean_x - mean_y;
  const double scale = std::max(std::abs(mean_x), std::abs(mean_y));
  const double se = std::sqrt(vx + vy);
  if (se <= constant_rel_tol * scale || se == 0.0) {
    return constant_result(difference, mean_x, mean_y, static_cast<double>(n_x + n_y - 2));
  }
  WelchResult r;
  r.difference = difference;
  r.se = se;
  r.t = difference / se;
  // Welch–Satterthwaite: df = (vx + vy)² / (vx²/(n_x − 1) + vy²/(n_y − 1)).
  r.df = (vx + vy) * (vx + vy) /
         (vx * vx / static_cast<double>(n_x - 1) + vy * vy / static_cast<double>(n_y - 1));
  r.p = two_sided_p(r.t, r.df);
  return r;
}

WelchResult welch_test(std::span<const double> x, std::span<const double> y) {
  if (x.size() < 2 || y.size() < 2) {
    throw InputError("Welch's test needs at least 2 values on each side, got " +
                     std::to_string(x.size()) + " and " + std::to_string(y.size()));
  }
  return welch_test(x.size(), gsl::mean(x), gsl::sd(x), y.size(), gsl::mean(y), gsl::sd(y));
}

WelchResult prediction_test(std::size_t n, double mean, double sd, double x) {
  if (n < 2) {
    throw InputError("a prediction test needs a reference of at least 2 values, got " +
                     std::to_string(n));
  }
  const double se = sd * std::sqrt(1.0 + 1.0 / static_cast<double>(n));
  const double difference = x - mean;
  const double scale = std::max(std::abs(mean), std::abs(x));
  if (se <= constant_rel_tol * scale || se == 0.0) {
    return constant_result(difference, x, mean, static_cast<double>(n - 1));
  }
  WelchResult r;
  r.difference = difference;
  r.se = se;
  r.t = difference / se;
  r.df = static_cast<double>(n - 1);
  r.p = two_sided_p(r.t, r.df);
  return r;
}

double kolmogorov_q(double lambda) {
  if (lambda <= 0.0) return 1.0;
  constexpr double pi = 3.14159265358979323846;
  if (lambda < 1.18) {
    // Small λ: the alternating series converges slowly; use the Jacobi-theta form of the
    // CDF, K(λ) = √(2π)/λ · Σ_{j>=1} exp(−(2j−1)²π²/(8λ²)), which converges fast there
    // (the switch point is that of Numerical Recipes §6.14).
    const double y = std::exp(-pi * pi / (8.0 * lambda * lambda));
    double sum = 0.0;
    for (int j = 1; j <= 20; ++j) {
      const double power = std::pow(y, static_cast<double>((2 * j - 1) * (2 * j - 1)));
      sum += power;
      if (power < 1e-17 * sum) break;
    }
    return std::clamp(1.0 - std::sqrt(2.0 * pi) / lambda * sum, 0.0, 1.0);
  }
  double sum = 0.0;
  double sign = 1.0;
  for (int j = 1; j <= 100; ++j) {
    const double term = std::exp(-2.0 * j * j * lambda * lambda);
    sum += sign * term;
    if (term < 1e-17 * sum) break;
    sign = -sign;
  }
  return std::clamp(2.0 * sum, 0.0, 1.0);
}

double ks_exact_p(std::size_t n, std::size_t m, std::size_t k) {
  if (n == 0 || m == 0) throw InputError("the KS test needs at least 1 value on each side");
  if (k == 0) return 1.0;
  // A random ordering of the pooled sample is a uniformly random monotone lattice path from
  // (0,0) to (n,m) (i values of x and j of y seen so far); D·n·m = max |i·m − j·n| on it.
  // w(i,j) = (paths from the origin to (i,j) that stay strictly inside |i·m − j·n| < k) /
  // C(i+j, i) obeys w(i,j) = w(i−1,j)·i/(i+j) + w(i,j−1)·j/(i+j), every term in [0, 1], so
  // nothing overflows. A point on or past the boundary gets the weight of the paths first
  // reaching it; each such path continues in C(n+m−i−j, n−i) ways, so its share of all
  // paths is w·C(i+j, i)·C(n+m−i−j, n−i)/C(n+m, n). Summing the first-hit shares (rather
  // than taking 1 − inside) keeps small p-values accurate.
  const auto outside = [&](std::size_t i, std::size_t j) {
    const auto a = static_cast<std::int64_t>(i * m);
    const auto b = static_cast<std::int64_t>(j * n);
    return static_cast<std::size_t>(std::llabs(a - b)) >= k;
  };
  const double log_total = log_choose(static_cast<double>(n + m), static_cast<double>(n));
  std::vector<double> w(m + 1, 0.0);  // row i of w, over j
  double p = 0.0;
  for (std::size_t i = 0; i <= n; ++i) {
    for (std::size_t j = 0; j <= m; ++j) {
      double value;
      if (i == 0 && j == 0) {
        value = 1.0;
      } else {
        const double s = static_cast<double>(i + j);
        const double from_left = i > 0 ? w[j] * static_cast<double>(i) / s : 0.0;  // w(i−1, j)
        const double from_below = j > 0 ? w[j - 1] * static_cast<double>(j) / s : 0.0;
        value = from_left + from_below;
      }
      if (outside(i, j)) {
        if (value > 0.0) {
          const double log_share =
              log_choose(static_cast<double>(i + j), static_cast<double>(i)) +
              log_choose(static_cast<double>(n + m - i - j), static_cast<double>(n - i)) -
              log_total;
          p += value * std::exp(log_share);
        }
        value = 0.0;  // paths past the boundary are counted once, at their first hit
      }
      w[j] = value;
    }
  }
  return std::clamp(p, 0.0, 1.0);
}

KsResult ks_test(std::span<const double> x, std::span<const double> y) {
  if (x.empty() || y.empty()) {
    throw InputError("the KS test needs at least 1 value on each side, got " +
                     std::to_string(x.size()) + " and " + std::to_string(y.size()));
  }
  std::vector<double> a(x.begin(), x.end());
  std::vector<double> b(y.begin(), y.end());
  std::sort(a.begin(), a.end());
  std::sort(b.begin(), b.end());
  const std::size_t n = a.size();
  const std::size_t m = b.size();
  // Walk the pooled values in order, stepping past every copy of a value on both sides
  // before comparing, so that ties never create a spurious step. In units of 1/(n·m) the
  // ECDF difference is the integer i·m − j·n.
  std::size_t i = 0;
  std::size_t j = 0;
  std::size_t k = 0;
  while (i < n && j < m) {
    const double v = std::min(a[i], b[j]);
    while (i < n && a[i] == v) ++i;
    while (j < m && b[j] == v) ++j;
    const auto diff = static_cast<std::int64_t>(i * m) - static_cast<std::int64_t>(j * n);
    k = std::max(k, static_cast<std::size_t>(std::llabs(diff)));
  }
  // Once one sample is exhausted the other's ECDF only rises towards 1, so the gap shrinks.
  KsResult r;
  r.d = static_cast<double>(k) / static_cast<double>(n * m);
  if (n * m <= ks_exact_limit) {
    r.p = ks_exact_p(n, m, k);
    r.exact = true;
  } else {
    const double ne = static_cast<double>(n) * static_cast<double>(m) / static_cast<double>(n + m);
    const double root = std::sqrt(ne);
    r.p = kolmogorov_q((root + 0.12 + 0.11 / root) * r.d);
    r.exact = false;
  }
  return r;
}

}  // namespace beadpack::stats
