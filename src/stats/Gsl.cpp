// Copyright (c) 2026 the beadpack authors
// SPDX-License-Identifier: MIT
#include "stats/Gsl.hpp"

#include <gsl/gsl_cdf.h>
#include <gsl/gsl_errno.h>
#include <gsl/gsl_histogram.h>
#include <gsl/gsl_statistics_double.h>

#include <cmath>
#include <memory>
#include <stdexcept>

namespace beadpack::stats::gsl {

namespace {
// GSL's default handler aborts the process; a library must not. Arguments are validated
// before each call, so a GSL error left would be a bug, reported as std::logic_error.
struct HandlerOff {
  HandlerOff() { gsl_set_error_handler_off(); }
};
const HandlerOff handler_off;
}  // namespace

double mean(std::span<const double> x) {
  if (x.empty()) throw std::logic_error("stats::gsl::mean of no values");
  return gsl_stats_mean(x.data(), 1, x.size());
}

double sd(std::span<const double> x) {
  if (x.size() < 2) return 0.0;
  return gsl_stats_sd(x.data(), 1, x.size());
}

double quantile_sorted(std::span<const double> sorted, double p) {
  if (sorted.empty()) throw std::logic_error("stats::gsl::quantile_sorted of no values");
  if (!(p >= 0.0 && p <= 1.0))
    throw std::logic_error("stats::gsl::quantile_sorted: p not in [0, 1]");
  return gsl_stats_quantile_from_sorted_data(sorted.data(), 1, sorted.size(), p);
}

double t_upper_tail(double t, double nu) {
  if (!(nu > 0.0)) throw std::logic_error("stats::gsl::t_upper_tail: nu must be > 0");
  if (std::isnan(t)) return t;
  return gsl_cdf_tdist_Q(t, nu);
}

double t_quantile(double p, double nu) {
  if (!(nu > 0.0)) throw std::logic_error("stats::gsl::t_quantile: nu must be > 0");
  if (!(p > 0.0 && p < 1.0)) throw std::logic_error("stats::gsl::t_quantile: p not in (0, 1)");
  return gsl_cdf_tdist_Pinv(p, nu);
}

std::vector<std::size_t> histogram_counts(std::span<const double> x, double lo, double hi,
                                          std::size_t bins) {
  if (!(lo < hi) || bins == 0) throw std::logic_error("stats::gsl::histogram_counts: bad range");
  std::unique_ptr<gsl_histogram, decltype(&gsl_histogram_free)> h(gsl_histogram_alloc(bins),
                                                                  &gsl_histogram_free);
  if (!h) throw std::bad_alloc();
  gsl_histogram_set_ranges_uniform(h.get(), lo, hi);
  std::vector<std::size_t> counts(bins, 0);
  for (double v : x) {
    // GSL's bins are half-open [lo, hi); the top edge belongs to the last bin here so that a
    // histogram over [min, max] counts every value.
    if (v == hi) {
      ++counts.back();
    } else if (gsl_histogram_increment(h.get(), v) != GSL_SUCCESS) {
      continue;  // outside [lo, hi): not counted, by contract
    }
  }
  for (std::size_t i = 0; i < bins; ++i)
    counts[i] += static_cast<std::size_t>(gsl_histogram_get(h.get(), i));
  return counts;
}

}  // namespace beadpack::stats::gsl
