// Copyright (c) 2026 the beadpack authors
// SPDX-License-Identifier: MIT
#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include "core/Packing.hpp"

namespace beadpack {

/// One pair of spheres closer than the sum of their radii.
struct Overlap {
  std::size_t i = 0;
  std::size_t j = 0;
  double depth = 0.0;     ///< r_i + r_j − |x_i − x_j|, m
  double relative = 0.0;  ///< depth over the smaller diameter
};

/// Problems that make a packing unusable: a non-finite number, a radius ≤ 0, a centre outside
/// the container, a species index without a name, array lengths that differ. Empty when valid.
std::vector<std::string> packing_problems(const Packing& packing);

/// Throws InputError listing the first problems of `packing_problems` (prefixed by `origin`,
/// e.g. the file name) when there are any.
void check_packing(const Packing& packing, const std::string& origin = "packing");

/// Every pair overlapping by more than `tolerance_rel` of the smaller diameter. Minimum image
/// on periodic box axes. Uses a cell grid: O(N) for a packing.
std::vector<Overlap> find_overlaps(const Packing& packing, double tolerance_rel = 0.0);

/// Largest pair overlap over the smaller diameter (0 when none).
double max_overlap_rel(const Packing& packing);

/// Largest wall overlap over the diameter of the sphere (0 when none).
double max_wall_overlap_rel(const Packing& packing);

}  // namespace beadpack
