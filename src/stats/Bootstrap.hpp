// Copyright (c) 2026 the beadpack authors
// SPDX-License-Identifier: MIT
//
// Percentile bootstrap confidence intervals: Efron, B. (1979) "Bootstrap methods: another
// look at the jackknife", Ann. Statist. 7, 1–26. doi:10.1214/aos/1176344552
#pragma once

#include <cstddef>
#include <cstdint>
#include <functional>
#include <span>

#include "stats/Summary.hpp"

namespace beadpack::stats {

/// A statistic of a sample (mean, median, sd, ...).
using Statistic = std::function<double(std::span<const double>)>;

/// How a bootstrap interval is drawn.
struct BootstrapOptions {
  std::size_t resamples = 2000;  ///< resamples drawn with replacement
  double level = 0.95;           ///< coverage aimed for, in (0, 1)
  std::uint64_t seed = 1;        ///< drives core's Rng, stream Stream::Bootstrap
  std::uint64_t index = 0;       ///< separates intervals drawn from one seed (e.g. per metric)
};

/// Percentile bootstrap interval of `statistic` over `x` (n >= 1): the (1 − level)/2 and
/// (1 + level)/2 quantiles (type 7) of the statistic over `resamples` resamples of size n.
/// The draws come from Rng::stream(seed, Stream::Bootstrap, index), so one seed gives one
/// interval on every build and thread count.
Interval bootstrap_ci(std::span<const double> x, const Statistic& statistic,
                      const BootstrapOptions& options = {});
/// The same for the mean.
Interval bootstrap_mean_ci(std::span<const double> x, const BootstrapOptions& options = {});

}  // namespace beadpack::stats
