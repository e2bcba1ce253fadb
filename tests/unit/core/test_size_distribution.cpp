// Copyright (c) 2026 the beadpack authors
// SPDX-License-Identifier: MIT
#include <catch2/catch.hpp>
#include <numbers>

#include "core/SizeDistribution.hpp"
#include "support/Tolerances.hpp"

using namespace beadpack;
using Catch::Matchers::WithinRel;

namespace {
// The closed form against values to 16 digits: a handful of exp/erf evaluations, each good to
// an ulp or two, and a few divisions; 1e-14 relative leaves room for that and no more.
constexpr double closed_form_rel = 1e-14;
}  // namespace

TEST_CASE("truncated normal: the mean against the closed form with table values", "[size]") {
  // N(10, 1) cut to [9, 12]: standardised limits −1 and 2. Mean = μ + σ(φ(−1) − φ(2))/(Φ(2) −
  // Φ(−1)) with the table values φ(1) = 0.2419707245191433, φ(2) = 0.05399096651318805,
  // Φ(2) = 0.9772498680518208, Φ(−1) = 0.15865525393145705 (e.g. Abramowitz & Stegun 26.1).
  const SizeDistribution d = SizeDistribution::normal(10.0, 1.0, 9.0, 12.0);
  const double table = 10.0 + (0.2419707245191433 - 0.05399096651318805) /
                                  (0.9772498680518208 - 0.15865525393145705);
  CHECK_THAT(d.mean_diameter(), WithinRel(table, closed_form_rel));
  // <d³> by 40-digit quadrature (mpmath): 1086.557071413973274...
  CHECK_THAT(d.mean_volume(),
             WithinRel(std::numbers::pi / 6.0 * 1086.5570714139732744, closed_form_rel));
}

TEST_CASE("truncated normal: symmetric cuts keep the mean, far tails keep their digits", "[size]") {
  // The paper's beads: N(2.25, 0.11) mm cut to [2.0, 2.5] mm, symmetric about the mean.
  // π<d³>/6 by 40-digit quadrature: 6.000883338829358e-9 m³.
  const SizeDistribution beads = SizeDistribution::normal(2.25e-3, 0.11e-3, 2.0e-3, 2.5e-3);
  CHECK_THAT(beads.mean_diameter(), WithinRel(2.25e-3, closed_form_rel));
  CHECK_THAT(beads.mean_volume(), WithinRel(6.000883338829358e-9, closed_form_rel));
  // N(0, 1) cut to [5, 6]: Φ(6) − Φ(5) ≈ 2.9e-7 is a difference of two numbers near 1, which
  // 1 − erfc would lose; the tail form keeps it. Mean 5.183147090477174, <d³>
  // 139.7110095818343 (40-digit quadrature).
  const SizeDistribution tail = SizeDistribution::normal(0.0, 1.0, 5.0, 6.0);
  CHECK_THAT(tail.mean_diameter(), WithinRel(5.183147090477174, closed_form_rel));
  CHECK_THAT(tail.mean_volume(),
             WithinRel(std::numbers::pi / 6.0 * 139.7110095818343, closed_form_rel));
}
