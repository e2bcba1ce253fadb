// Copyright (c) 2026 the beadpack authors
// SPDX-License-Identifier: MIT
// Cluster statistics of the contact network (percolation of the L-L network: Hassan et al.,
// see ../shared/seed, §4.2); the graph algorithms are Boost.Graph's, behind GraphAdaptor.
#include "analysis/Network.hpp"

#include <algorithm>
#include <cmath>
#include <map>

#include "analysis/GraphAdaptor.hpp"

namespace beadpack {

NetworkStats compute_network(const Packing& packing, const Contacts& contacts,
                             std::optional<std::size_t> species, const Region& sensor,
                             bool exact_only) {
  // Nodes: the selected particles, renumbered 0 .. nodes − 1.
  constexpr std::uint32_t none = ~std::uint32_t{0};
  std::vector<std::uint32_t> node(packing.size(), none);
  std::vector<std::uint32_t> particle;
  for (std::size_t i = 0; i < packing.size(); ++i) {
    if (species && packing.species[i] != *species) continue;
    node[i] = static_cast<std::uint32_t>(particle.size());
    particle.push_back(static_cast<std::uint32_t>(i));
  }
  std::vector<std::uint32_t> from;
  std::vector<std::uint32_t> to;
  std::vector<std::uint32_t> pair_index;
  for (std::size_t k = 0; k < contacts.size(); ++k) {
    if (exact_only && !contacts.exact[k]) continue;
    const std::uint32_t a = node[contacts.i[k]];
    const std::uint32_t b = node[contacts.j[k]];
    if (a == none || b == none) continue;
    from.push_back(a);
    to.push_back(b);
    pair_index.push_back(static_cast<std::uint32_t>(k));
  }
  NetworkStats s;
  s.nodes = particle.size();
  s.edges = from.size();
  if (s.nodes == 0) return s;
  const ComponentLabels comp = connected_components(s.nodes, from, to);
  s.components = comp.count;
  std::vector<std::size_t> size(comp.count, 0);
  for (auto l : comp.label) ++size[l];
  s.largest_fraction = static_cast<double>(*std::max_element(size.begin(), size.end())) /
                       static_cast<double>(s.nodes);
  std::map<std::size_t, std::size_t> histogram;
  for (auto n : size) ++histogram[n];
  s.size_distribution.assign(histogram.begin(), histogram.end());

  const Container& c = packing.container;
  if (!c.is_cylinder() && c.periodic[2]) {
    const double lz = c.size.z();
    std::vector<std::int32_t> shift(from.size());
    for (std::size_t e = 0; e < from.size(); ++e) {
      const double raw = packing.x[particle[to[e]]].z() - packing.x[particle[from[e]]].z();
      shift[e] = -static_cast<std::int32_t>(std::lround(raw / lz));
    }
    const auto wraps = wrapping_components(s.nodes, from, to, shift, comp);
    s.spans = std::any_of(wraps.begin(), wraps.end(), [](std::uint8_t w) { return w != 0; });
    return s;
  }
  std::vector<std::uint8_t> reach(comp.count, 0);  // bit 0: bottom, bit 1: top
  for (std::size_t v = 0; v < s.nodes; ++v) {
    const std::size_t i = particle[v];
    if (packing.x[i].z() - packing.r[i] <= sensor.lower.z()) reach[comp.label[v]] |= 1;
    if (packing.x[i].z() + packing.r[i] >= sensor.upper.z()) reach[comp.label[v]] |= 2;
  }
  s.spans = std::any_of(reach.begin(), reach.end(), [](std::uint8_t r) { return r == 3; });
  return s;
}

}  // namespace beadpack
