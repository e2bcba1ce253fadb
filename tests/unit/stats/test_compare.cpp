// Copyright (c) 2026 the beadpack authors
// SPDX-License-Identifier: MIT
#include <catch2/catch.hpp>
#include <cmath>
#include <set>
#include <vector>

#include "core/Errors.hpp"
#include "stats/Compare.hpp"
#include "support/Tolerances.hpp"

using namespace beadpack;
using Catch::Matchers::WithinRel;

namespace {
stats::MethodSamples method(const std::string& name, std::vector<double> phi,
                            std::vector<double> wall) {
  stats::MethodSamples m;
  m.method = name;
  m.metrics["packing_fraction.sensor"] = std::move(phi);
  m.wall_s = std::move(wall);
  return m;
}
}  // namespace

TEST_CASE("compare: dem is the reference when present, else the first method", "[stats]") {
  std::vector<stats::MethodSamples> ms{method("deposition", {0.58}, {1}),
                                       method("dem", {0.6}, {2})};
  CHECK(stats::default_reference(ms) == 1);
  ms.pop_back();
  ms.push_back(method("ls", {0.64}, {1}));
  CHECK(stats::default_reference(ms) == 0);
}

TEST_CASE("compare: per-method summaries and differences from the reference", "[stats]") {
  std::vector<stats::MethodSamples> ms{method("dem", {0.60, 0.61, 0.62}, {10, 12, 14}),
                                       method("deposition", {0.57, 0.58, 0.59}, {1, 1, 1}),
                                       method("ls", {0.64}, {3})};
  ms[1].metrics["network.L-L.spans"] = {1, 1, 1};  // a metric only one method has
  const stats::Comparison c = stats::compare(ms, 0);
  REQUIRE(c.methods == std::vector<std::string>{"dem", "deposition", "ls"});
  REQUIRE(c.metrics.size() == 2);
  const auto& spans = c.metrics[0];
  CHECK(spans.metric == "network.L-L.spans");  // sorted by name
  CHECK(spans.per_method[0].n == 0);
  CHECK_FALSE(spans.vs_reference[1].welch_p);  // undefined: dem has no value
  const auto& phi = c.metrics[1];
  CHECK_THAT(phi.per_method[0].mean, WithinRel(0.61, tol::round_off));
  CHECK_THAT(phi.vs_reference[1].difference, WithinRel(-0.03, tol::two_paths));
  // Equal sds 0.01, n = 3: t = −0.03/√(2·0.0001/3) = −3.674, df = 4, p = 1 − √(27/35)·39/35
  // (the hand example of tests/validation/stats); KS: fully separated, p = 2/C(6,3) = 0.1.
  CHECK_THAT(phi.vs_reference[1].welch_p.value_or(-1.0),
             WithinRel(1.0 - std::sqrt(27.0 / 35.0) * 39.0 / 35.0, tol::two_paths));
  CHECK_THAT(phi.vs_reference[1].ks_p.value_or(-1.0), WithinRel(0.1, tol::geometry));
  // ls has one run: no Welch p, but KS is defined (p = 1/4 + ... ≥ 0.5 for 1 vs 3).
  CHECK_FALSE(phi.vs_reference[2].welch_p);
  CHECK(phi.vs_reference[2].ks_p.value_or(-1.0) > 0.0);
  CHECK_FALSE(phi.vs_reference[0].welch_p);  // the reference against itself: undefined
  CHECK_THAT(c.wall_s[0].mean, WithinRel(12.0, tol::round_off));
  const std::string md = stats::comparison_markdown(c, "quick");
  CHECK(md.find("| packing_fraction.sensor | 0.61 ± 0.01 (3) |") != std::string::npos);
  CHECK(md.find("deposition − dem") != std::string::npos);
  CHECK(md.find("Wall time") != std::string::npos);
  CHECK_THROWS_AS(stats::compare(ms, 3), InputError);
  CHECK_THROWS_AS(stats::compare({}, 0), InputError);
}

TEST_CASE("derived seeds: reproducible, distinct, and 31-bit", "[stats]") {
  std::set<std::uint64_t> seen;
  for (std::size_t k = 1; k <= 1000; ++k) {
    const std::uint64_t s = stats::derived_seed(1, k);
    CHECK(s < (std::uint64_t{1} << 31));
    seen.insert(s);
  }
  CHECK(seen.size() == 1000);
  CHECK(stats::derived_seed(7, 3) == stats::derived_seed(7, 3));
  CHECK(stats::derived_seed(7, 3) != stats::derived_seed(8, 3));
}
