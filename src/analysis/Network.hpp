// Copyright (c) 2026 the beadpack authors
// SPDX-License-Identifier: MIT
#pragma once

// The contact network as a percolation instrument (Hassan et al., §4.2: small beads break up
// the L-L network): connected components, the largest cluster, and whether one cluster spans
// the sensor from bottom to top.

#include <cstdint>
#include <optional>
#include <utility>
#include <vector>

#include "analysis/Contacts.hpp"
#include "core/Packing.hpp"
#include "geometry/Region.hpp"

namespace beadpack {

struct NetworkStats {
  std::size_t nodes = 0;          ///< particles in the network
  std::size_t edges = 0;          ///< contacts between them
  std::size_t components = 0;     ///< connected clusters, single particles included
  double largest_fraction = 0.0;  ///< particles in the largest cluster over `nodes`
  /// One cluster reaches both the bottom (some member with z − r ≤ sensor bottom) and the top
  /// (z + r ≥ sensor top) of the sensor; along a periodic z axis: a cluster that wraps onto
  /// its own periodic image.
  bool spans = false;
  std::vector<std::pair<std::size_t, std::size_t>>
      size_distribution;  ///< (size, clusters), by size
};

/// The network of the particles of `species` (all particles when empty) joined by the
/// contacts among them (gap-0 contacts only with `exact_only`).
NetworkStats compute_network(const Packing& packing, const Contacts& contacts,
                             std::optional<std::size_t> species, const Region& sensor,
                             bool exact_only = false);

}  // namespace beadpack
