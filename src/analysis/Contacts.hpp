// Copyright (c) 2026 the beadpack authors
// SPDX-License-Identifier: MIT
#pragma once

// Contacts with the capillary rule of the paper (Hassan et al., §2, eq. 1): two beads whose
// surfaces are at most gap = 2 r_c apart cannot be separated by the infiltrating liquid and
// become joined pores; gap 0 is the true contact network.

#include <cstdint>
#include <vector>

#include "core/Packing.hpp"
#include "neighbors/Domain.hpp"

namespace beadpack {

/// Relative round-off allowed in "touching": a pair is an exact contact when its surface gap
/// is at most this fraction of r_i + r_j.
inline constexpr double exact_contact_rel = 1e-9;

/// Every pair (i < j) whose surface gap is at most `gap` (plus the round-off allowance), with
/// the separations. Minimum image on periodic box axes.
struct Contacts {
  double gap = 0.0;                 ///< m
  std::vector<std::uint32_t> i;     ///< lower index of each pair
  std::vector<std::uint32_t> j;     ///< higher index
  std::vector<double> distance;     ///< centre distance |x_i − x_j| (minimum image), m
  std::vector<double> separation;   ///< surface gap distance − r_i − r_j (< 0: overlap), m
  std::vector<std::uint8_t> exact;  ///< 1 when the pair also touches at gap 0

  std::size_t size() const { return i.size(); }
};

/// The neighbor-search domain of a packing: the container's, widened on closed axes to hold
/// every sphere (a dump may have beads above the nominal container top).
Domain packing_domain(const Packing& packing);

/// Contacts at `gap` (m, ≥ 0) from the shared neighbor builder (skin = gap): O(N).
Contacts find_contacts(const Packing& packing, double gap);

}  // namespace beadpack
