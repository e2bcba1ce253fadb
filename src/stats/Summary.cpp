// Copyright (c) 2026 the beadpack authors
// SPDX-License-Identifier: MIT
#include "stats/Summary.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "core/Errors.hpp"
#include "stats/Gsl.hpp"

namespace beadpack::stats {

namespace {
void require_level(double level) {
  if (!(level > 0.0 && level < 1.0)) {
    throw InputError("confidence level " + format_value(level) + " is not in (0, 1)");
  }
}
}  // namespace

double mean(std::span<const double> x) {
  if (x.empty()) throw InputError("the mean of an empty sample is undefined");
  return gsl::mean(x);
}

double sd(std::span<const double> x) { return gsl::sd(x); }

double standard_error(std::span<const double> x) {
  if (x.empty()) throw InputError("the standard error of an empty sample is undefined");
  return gsl::sd(x) / std::sqrt(static_cast<double>(x.size()));
}

Interval t_confidence_interval(std::span<const double> x, double level) {
  require_level(level);
  if (x.size() < 2) {
    throw InputError("a t confidence interval needs at least 2 values, got " +
                     std::to_string(x.size()));
  }
  const double m = gsl::mean(x);
  const double half =
      gsl::t_quantile(0.5 * (1.0 + level), static_cast<double>(x.size() - 1)) * standard_error(x);
  return {m - half, m + half};
}

Summary summarize(std::span<const double> x, double level) {
  require_level(level);
  Summary s;
  s.n = x.size();
  if (x.empty()) return s;
  std::vector<double> sorted(x.begin(), x.end());
  std::sort(sorted.begin(), sorted.end());
  s.mean = gsl::mean(x);
  s.sd = gsl::sd(x);
  s.se = s.sd / std::sqrt(static_cast<double>(s.n));
  s.min = sorted.front();
  s.max = sorted.back();
  s.median = gsl::quantile_sorted(sorted, 0.5);
  if (s.n >= 2) {
    const Interval ci = t_confidence_interval(x, level);
    s.ci_low = ci.low;
    s.ci_high = ci.high;
  } else {
    s.ci_low = s.ci_high = s.mean;
  }
  return s;
}

std::vector<double> quantiles(std::span<const double> x, std::span<const double> p) {
  if (x.empty()) throw InputError("quantiles of an empty sample are undefined");
  std::vector<double> sorted(x.begin(), x.end());
  std::sort(sorted.begin(), sorted.end());
  std::vector<double> q;
  q.reserve(p.size());
  for (double pi : p) {
    if (!(pi >= 0.0 && pi <= 1.0)) {
      throw InputError("quantile probability " + format_value(pi) + " is not in [0, 1]");
    }
    q.push_back(gsl::quantile_sorted(sorted, pi));
  }
  return q;
}

double quantile(std::span<const double> x, double p) {
  const double ps[1] = {p};
  return quantiles(x, ps).front();
}

Histogram histogram(std::span<const double> x, double lo, double hi, std::size_t bins) {
  if (!(lo < hi)) {
    throw InputError("histogram range [" + format_value(lo) + ", " + format_value(hi) +
                     "] is empty");
  }
  if (bins == 0) throw InputError("a histogram needs at least 1 bin");
  return {lo, hi, gsl::histogram_counts(x, lo, hi, bins)};
}

Histogram histogram(std::span<const double> x, std::size_t bins) {
  if (x.empty()) throw InputError("a histogram of an empty sample has no range");
  const auto [lo, hi] = std::minmax_element(x.begin(), x.end());
  if (*lo == *hi) return histogram(x, *lo - 0.5, *hi + 0.5, bins);
  return histogram(x, *lo, *hi, bins);
}

}  // namespace beadpack::stats
