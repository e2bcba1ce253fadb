// Copyright (c) 2026 the beadpack authors
// SPDX-License-Identifier: MIT
#pragma once

#include <cstddef>
#include <span>
#include <vector>

namespace beadpack::stats {

/// Descriptive statistics of one sample (in the sample's own unit).
struct Summary {
  std::size_t n = 0;
  double mean = 0.0;
  double sd = 0.0;      ///< sample standard deviation (divisor n − 1); 0 when n < 2
  double se = 0.0;      ///< standard error of the mean, sd/√n
  double ci_low = 0.0;  ///< t-based confidence interval of the mean (= mean when n < 2)
  double ci_high = 0.0;
  double min = 0.0;
  double max = 0.0;
  double median = 0.0;
};

/// Summary of `x` with a `level` (e.g. 0.95) t-based confidence interval of the mean:
/// mean ± t_{(1+level)/2, n−1} · sd/√n (Student 1908). An empty sample gives n = 0 and zeros.
Summary summarize(std::span<const double> x, double level = 0.95);

/// Arithmetic mean, sample sd (divisor n − 1) and standard error sd/√n.
double mean(std::span<const double> x);
double sd(std::span<const double> x);
double standard_error(std::span<const double> x);

/// The t-based confidence interval of the mean at `level` (0 < level < 1); n >= 2.
struct Interval {
  double low = 0.0;
  double high = 0.0;
};
Interval t_confidence_interval(std::span<const double> x, double level = 0.95);

/// The p-quantile (p in [0, 1]) by linear interpolation between order statistics, position
/// (n − 1)·p (Hyndman & Fan 1996 type 7, R's and numpy's default). n >= 1; `x` need not be sorted.
double quantile(std::span<const double> x, double p);
/// Several quantiles with one sort.
std::vector<double> quantiles(std::span<const double> x, std::span<const double> p);

/// Equal-width histogram: `bins` bins over [lo, hi]; the top edge is in the last bin.
struct Histogram {
  double lo = 0.0;
  double hi = 0.0;
  std::vector<std::size_t> counts;
  /// Lower edge of bin i.
  double edge(std::size_t i) const {
    return lo + (hi - lo) * static_cast<double>(i) / static_cast<double>(counts.size());
  }
};
/// Histogram of `x` over [lo, hi] (lo < hi, bins >= 1); values outside are not counted.
Histogram histogram(std::span<const double> x, double lo, double hi, std::size_t bins);
/// Histogram over [min x, max x] (a constant sample gets the range [x − 0.5, x + 0.5]).
Histogram histogram(std::span<const double> x, std::size_t bins);

}  // namespace beadpack::stats
