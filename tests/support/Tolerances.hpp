// Copyright (c) 2026 the beadpack authors
// SPDX-License-Identifier: MIT
#pragma once

// Named tolerances of the test suite, each with the reason for its size. A tolerance that
// belongs to one test only (a measured spread, a physical error bound) stays a named constant
// at the top of that test file, with its reason there.
namespace beadpack::tol {

/// One or two roundings from the exact value (a product or quotient of exact inputs, a
/// decimal read back): a few ulp, 2.2e-16 each.
inline constexpr double few_ulp = 1e-15;
/// Round-off of a few dozen double operations on O(1) quantities.
inline constexpr double round_off = 1e-12;
/// Round-off accumulated over 10^4–10^5 steps on the same quantities (the energy over the
/// collisions of an event-driven run, a sum shifted by a large constant): about √N–N times
/// one step's, still far below any physical effect.
inline constexpr double accumulated = 1e-10;
/// Round-off in geometry that involves square roots of differences (cancellation).
inline constexpr double geometry = 1e-9;
/// One figure computed by two code paths (φ by the packer and by the analysis, a summary by
/// stats and again by hand): sums in another order and differences of nearly equal numbers;
/// 1e-9 is far above their round-off and far below any physical or statistical difference.
inline constexpr double two_paths = 1e-9;
/// The overlap (over the smaller diameter) a hard-sphere or geometric packing may keep: ls
/// refuses more as a RunError (LsControl::overlap_limit_rel, the same 1e-12) and deposition's
/// closed-form rest positions leave round-off only.
inline constexpr double hard_overlap_rel = 1e-12;

/// A reference value printed with `digits` significant digits (a table, a paper, another
/// program's output) is off by up to half a unit of its last digit: one unit, relative.
inline constexpr double printed_digits(int digits) {
  double t = 1.0;
  for (int i = 1; i < digits; ++i) t /= 10.0;
  return t;
}

}  // namespace beadpack::tol
