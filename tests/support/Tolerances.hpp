// Copyright (c) 2026 the beadpack authors
// SPDX-License-Identifier: MIT
#pragma once

// Named tolerances of the test suite, each with the reason for its size.
namespace beadpack::tol {

/// Round-off of a few dozen double operations on O(1) quantities.
inline constexpr double round_off = 1e-12;
/// Round-off in geometry that involves square roots of differences (cancellation).
inline constexpr double geometry = 1e-9;
/// An overlap a hard-sphere or geometric packer may leave: round-off only (issues 4, 5).
inline constexpr double hard_overlap_rel = 1e-12;

}  // namespace beadpack::tol
