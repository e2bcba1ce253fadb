// Copyright (c) 2026 the beadpack authors
// SPDX-License-Identifier: MIT
//
// regress on synthetic sets with fixed seeds: a clear shift is caught, an unchanged set of
// the same distribution passes, at alpha = 0.01 with the Holm correction over all metrics.
#include <catch2/catch.hpp>
#include <string>
#include <vector>

#include "core/Rng.hpp"
#include "stats/Regress.hpp"

using namespace beadpack;

namespace {
// 20 metrics of 10 runs each, metric i ~ N(1 + i, (0.01·(1 + i))²); `shift` (in sds) moves
// metric 3 only.
stats::GroupedSamples synthetic(std::uint64_t seed, double shift) {
  stats::GroupedSamples g;
  Rng rng = Rng::stream(seed, Stream::Positions);
  for (int i = 0; i < 20; ++i) {
    const double mean = 1.0 + i;
    const double sd = 0.01 * mean;
    auto& v = g["deposition"]["m" + std::to_string(100 + i)];
    for (int run = 0; run < 10; ++run) {
      const double z = rng.normal();
      v.push_back(mean + sd * (z + (i == 3 ? shift : 0.0)));
    }
  }
  return g;
}
}  // namespace

TEST_CASE("regress: the same distribution passes, fresh seeds", "[stats][validation]") {
  const auto ref = stats::make_reference(synthetic(1, 0.0));
  // Family-wise error at most 1 %: over 5 fresh sets, none should fail (P ≤ 5 %; with
  // these fixed seeds none does).
  for (std::uint64_t seed = 2; seed <= 6; ++seed) {
    const auto r = stats::regress(ref, synthetic(seed, 0.0), 0.01);
    CHECK(r.tests == 40);
    CHECK_FALSE(r.failed());
  }
}

TEST_CASE("regress: a 3-sd shift of one metric is caught and named", "[stats][validation]") {
  const auto ref = stats::make_reference(synthetic(1, 0.0));
  // n = 10 a side, shift 3σ: Welch t ≈ 3/√(2/10) = 6.7 on ~18 df, raw p ~ 3e-6, far below
  // the strictest Holm threshold 0.01/40 = 2.5e-4.
  const auto r = stats::regress(ref, synthetic(2, 3.0), 0.01);
  REQUIRE(r.failed());
  const auto f = r.failures();
  REQUIRE(f.size() == 1);
  CHECK(f[0]->metric == "m103");
  CHECK(f[0]->welch_p.value_or(1.0) < 1e-4);
}
