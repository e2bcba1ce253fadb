// Copyright (c) 2026 the beadpack authors
// SPDX-License-Identifier: MIT
//
// The logic of `beadpack compare`, on plain data: for each method, the values each metric
// took over K seeds; out come summaries per method and each method's difference from the
// reference method with Welch's and the Kolmogorov–Smirnov p-values (HypothesisTests.hpp).
#pragma once

#include <cstddef>
#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "stats/Summary.hpp"

namespace beadpack::stats {

/// Metric name ("packing_fraction.sensor", "coordination.L-L.mean", ...) → one value per run.
using MetricSamples = std::map<std::string, std::vector<double>>;

/// The runs of one method: the metrics of each run (pooled per metric) and their wall times.
struct MethodSamples {
  std::string method;
  MetricSamples metrics;
  std::vector<double> wall_s;  ///< s, one per run
};

/// One method against the reference method on one metric.
struct Difference {
  double difference = 0.0;        ///< mean(method) − mean(reference), in the metric's unit
  std::optional<double> welch_p;  ///< two-sided Welch p-value; empty when n < 2 on a side
  std::optional<double> ks_p;     ///< two-sided KS p-value; empty when a side has no values
};

/// One metric across methods (indices as in Comparison::methods).
struct MetricComparison {
  std::string metric;
  std::vector<Summary> per_method;       ///< n = 0 where a method has no value of it
  std::vector<Difference> vs_reference;  ///< the reference's own entry: 0, no p-values
};

struct Comparison {
  std::vector<std::string> methods;
  std::size_t reference = 0;              ///< index into methods
  std::vector<Summary> wall_s;            ///< per method, s
  std::vector<MetricComparison> metrics;  ///< sorted by metric name
};

/// The reference method of a comparison: "dem" when present, else the first.
std::size_t default_reference(const std::vector<MethodSamples>& methods);

/// Compares every metric any method has; `reference` indexes `methods` (at least one).
Comparison compare(const std::vector<MethodSamples>& methods, std::size_t reference);

/// compare.md: a Markdown table of mean ± sd per method, and per other method its
/// difference from the reference with Welch and KS p-values; then the wall times.
std::string comparison_markdown(const Comparison& comparison, const std::string& title);

/// The seed of run k (k = 1, 2, ...) of a batch with base seed `base`: the first draw of
/// Rng::stream(base, Stream::Seeds, k), shifted to 31 bits so that it reads back through
/// any integer flag (`beadpack run --seed`). Every method of a comparison uses the same
/// seed k, so that their runs draw the same bead population (common random numbers).
std::uint64_t derived_seed(std::uint64_t base, std::size_t k);

/// Significant digits for tables: `value` with 4 significant digits ("n/a" for NaN).
std::string format_short(double value);

}  // namespace beadpack::stats
