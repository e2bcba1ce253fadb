// Copyright (c) 2026 the beadpack authors
// SPDX-License-Identifier: MIT
#include "stats/Compare.hpp"

#include <cmath>
#include <cstdio>
#include <set>
#include <sstream>

#include "core/Errors.hpp"
#include "core/Rng.hpp"
#include "stats/HypothesisTests.hpp"

namespace beadpack::stats {

std::size_t default_reference(const std::vector<MethodSamples>& methods) {
  for (std::size_t i = 0; i < methods.size(); ++i) {
    if (methods[i].method == "dem") return i;
  }
  return 0;
}

Comparison compare(const std::vector<MethodSamples>& methods, std::size_t reference) {
  if (methods.empty()) throw InputError("a comparison needs at least one method");
  if (reference >= methods.size()) {
    throw InputError("reference method index " + std::to_string(reference) + " is out of range");
  }
  Comparison c;
  c.reference = reference;
  std::set<std::string> names;
  for (const auto& m : methods) {
    c.methods.push_back(m.method);
    c.wall_s.push_back(summarize(m.wall_s));
    for (const auto& [name, values] : m.metrics) names.insert(name);
  }
  static const std::vector<double> none;
  for (const auto& name : names) {
    MetricComparison row;
    row.metric = name;
    const auto values_of = [&](const MethodSamples& m) -> const std::vector<double>& {
      const auto it = m.metrics.find(name);
      return it == m.metrics.end() ? none : it->second;
    };
    const auto& ref = values_of(methods[reference]);
    for (std::size_t i = 0; i < methods.size(); ++i) {
      const auto& values = values_of(methods[i]);
      row.per_method.push_back(summarize(values));
      Difference d;
      if (i != reference && !values.empty() && !ref.empty()) {
        d.difference = row.per_method.back().mean - summarize(ref).mean;
        if (values.size() >= 2 && ref.size() >= 2) d.welch_p = welch_test(values, ref).p;
        d.ks_p = ks_test(values, ref).p;
      }
      row.vs_reference.push_back(d);
    }
    c.metrics.push_back(std::move(row));
  }
  return c;
}

std::string format_short(double value) {
  if (std::isnan(value)) return "n/a";
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.4g", value);
  return buffer;
}

namespace {
std::string p_text(const std::optional<double>& p) { return p ? format_short(*p) : "n/a"; }
}  // namespace

std::string comparison_markdown(const Comparison& c, const std::string& title) {
  std::ostringstream md;
  const std::string& ref = c.methods[c.reference];
  md << "# " << title << "\n\n";
  md << "Mean ± sd over the seeds of each method (n runs). For each other method, Δ is its "
        "mean minus "
     << ref
     << "'s, with the two-sided Welch p-value (pW) and the "
        "two-sample Kolmogorov–Smirnov p-value (pKS). No multiple-testing correction is "
        "applied here: with many metrics, a few p < 0.05 are expected by chance.\n\n";
  md << "| metric |";
  for (const auto& m : c.methods) md << " " << m << " |";
  for (std::size_t i = 0; i < c.methods.size(); ++i) {
    if (i != c.reference) md << " " << c.methods[i] << " − " << ref << " (pW, pKS) |";
  }
  md << "\n|---|";
  for (std::size_t i = 0; i < 2 * c.methods.size() - 1; ++i) md << "---|";
  md << "\n";
  for (const auto& row : c.metrics) {
    md << "| " << row.metric << " |";
    for (const auto& s : row.per_method) {
      if (s.n == 0) {
        md << " — |";
      } else {
        md << " " << format_short(s.mean) << " ± " << format_short(s.sd) << " (" << s.n << ") |";
      }
    }
    for (std::size_t i = 0; i < c.methods.size(); ++i) {
      if (i == c.reference) continue;
      if (row.per_method[i].n == 0 || row.per_method[c.reference].n == 0) {
        md << " — |";
        continue;
      }
      const auto& d = row.vs_reference[i];
      md << " " << format_short(d.difference) << " (" << p_text(d.welch_p) << ", " << p_text(d.ks_p)
         << ") |";
    }
    md << "\n";
  }
  md << "\n## Wall time per run (s)\n\n| method | mean ± sd | min | max | runs "
        "|\n|---|---|---|---|---|\n";
  for (std::size_t i = 0; i < c.methods.size(); ++i) {
    const auto& s = c.wall_s[i];
    md << "| " << c.methods[i] << " | " << format_short(s.mean) << " ± " << format_short(s.sd)
       << " | " << format_short(s.min) << " | " << format_short(s.max) << " | " << s.n << " |\n";
  }
  return md.str();
}

std::uint64_t derived_seed(std::uint64_t base, std::size_t k) {
  Rng rng = Rng::stream(base, Stream::Seeds, static_cast<std::uint64_t>(k));
  return rng.next_u64() >> 33;
}

}  // namespace beadpack::stats
