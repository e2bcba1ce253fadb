// Copyright (c) 2026 the beadpack authors
// SPDX-License-Identifier: MIT
// Capillary contact rule: Hassan et al. (see ../shared/seed), §2, eq. 1 (r_c = 2σ cosθ / P).
#include "analysis/Contacts.hpp"

#include <algorithm>
#include <cmath>

#include "neighbors/NeighborList.hpp"

namespace beadpack {

Domain packing_domain(const Packing& packing) {
  Domain d = Domain::of(packing.container);
  for (std::size_t i = 0; i < packing.size(); ++i) {
    for (int a = 0; a < 3; ++a) {
      if (d.periodic[static_cast<std::size_t>(a)]) continue;
      d.lower[a] = std::min(d.lower[a], packing.x[i][a] - packing.r[i]);
      d.upper[a] = std::max(d.upper[a], packing.x[i][a] + packing.r[i]);
    }
  }
  return d;
}

Contacts find_contacts(const Packing& packing, double gap) {
  Contacts c;
  c.gap = gap;
  if (packing.size() < 2) return c;
  const Domain domain = packing_domain(packing);
  // The builder keeps pairs strictly closer than r_i + r_j + skin; the skin is widened by the
  // round-off allowance so that pairs at exactly the gap (lattices) are not lost.
  const double slack = 2.0 * exact_contact_rel * packing.max_radius();
  const NeighborList list = build_neighbor_list(domain, packing.x, packing.r, gap + 2.0 * slack,
                                                NeighborList::Kind::Half);
  for (std::size_t a = 0; a < packing.size(); ++a) {
    for (std::uint32_t b : list.of(a)) {
      const double sum = packing.r[a] + packing.r[b];
      const double dist = domain.minimum_image(packing.x[b] - packing.x[a]).norm();
      const double sep = dist - sum;
      const double allowance = exact_contact_rel * sum;
      if (sep > gap + allowance) continue;
      c.i.push_back(static_cast<std::uint32_t>(a));
      c.j.push_back(b);
      c.distance.push_back(dist);
      c.separation.push_back(sep);
      c.exact.push_back(sep <= allowance ? 1 : 0);
    }
  }
  return c;
}

}  // namespace beadpack
