// Copyright (c) 2026 the beadpack authors
// SPDX-License-Identifier: MIT
//
// Percentile bootstrap, Efron (1979) doi:10.1214/aos/1176344552.
#include "stats/Bootstrap.hpp"

#include <string>
#include <vector>

#include "core/Errors.hpp"
#include "core/Rng.hpp"

namespace beadpack::stats {

Interval bootstrap_ci(std::span<const double> x, const Statistic& statistic,
                      const BootstrapOptions& options) {
  if (x.empty()) throw InputError("a bootstrap interval of an empty sample is undefined");
  if (options.resamples < 2) {
    throw InputError("bootstrap resamples " + std::to_string(options.resamples) +
                     " is too few: at least 2");
  }
  if (!(options.level > 0.0 && options.level < 1.0)) {
    throw InputError("bootstrap level " + format_value(options.level) + " is not in (0, 1)");
  }
  Rng rng = Rng::stream(options.seed, Stream::Bootstrap, options.index);
  const std::size_t n = x.size();
  std::vector<double> resample(n);
  std::vector<double> values(options.resamples);
  for (auto& v : values) {
    for (auto& r : resample) r = x[rng.below(n)];
    v = statistic(resample);
  }
  const double p[2] = {0.5 * (1.0 - options.level), 0.5 * (1.0 + options.level)};
  const std::vector<double> q = quantiles(values, p);
  return {q[0], q[1]};
}

Interval bootstrap_mean_ci(std::span<const double> x, const BootstrapOptions& options) {
  return bootstrap_ci(
      x, [](std::span<const double> s) { return mean(s); }, options);
}

}  // namespace beadpack::stats
