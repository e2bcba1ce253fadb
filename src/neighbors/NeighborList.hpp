// Copyright (c) 2026 the beadpack authors
// SPDX-License-Identifier: MIT
#pragma once

#include <cstdint>
#include <span>
#include <vector>

#include "neighbors/CellGrid.hpp"

namespace beadpack {

/// Pairs within reach as a CSR list (freud's NeighborList): the neighbors of i are
/// `neighbors[offsets[i] .. offsets[i+1])`, sorted by index.
struct NeighborList {
  enum class Kind {
    Half,  ///< each pair once, under its lower index (j > i)
    Full,  ///< each pair under both spheres
  };

  Kind kind = Kind::Half;
  std::vector<std::uint32_t> offsets{0};
  std::vector<std::uint32_t> neighbors;

  std::size_t sphere_count() const { return offsets.size() - 1; }
  std::size_t entry_count() const { return neighbors.size(); }
  std::span<const std::uint32_t> of(std::size_t i) const {
    return {neighbors.data() + offsets[i], neighbors.data() + offsets[i + 1]};
  }
};

/// The only neighbor builder. Keeps its grid and scratch between builds, so a rebuild of the
/// same system allocates nothing.
class NeighborBuilder {
 public:
  /// `r_min`, `r_max`: the radii it will see (m); `skin`: the extra reach of each pair (m).
  NeighborBuilder(const Domain& domain, double r_min, double r_max, double skin);

  /// Every pair with |x_i − x_j| < r_i + r_j + skin (minimum image on periodic axes).
  void build(std::span<const Vec3> x, std::span<const double> r, NeighborList::Kind kind,
             NeighborList& out);

  double skin() const { return m_skin; }

 private:
  CellGrid m_grid;
  double m_skin;
  std::vector<std::uint32_t> m_pair_i;
  std::vector<std::uint32_t> m_pair_j;
  std::vector<std::uint32_t> m_row;
};

/// One-shot convenience: a builder used once.
NeighborList build_neighbor_list(const Domain& domain, std::span<const Vec3> x,
                                 std::span<const double> r, double skin,
                                 NeighborList::Kind kind = NeighborList::Kind::Half);

}  // namespace beadpack
