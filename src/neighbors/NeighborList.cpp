// Copyright (c) 2026 the beadpack authors
// SPDX-License-Identifier: MIT
#include "neighbors/NeighborList.hpp"

#include <algorithm>
#include <stdexcept>

namespace beadpack {

NeighborBuilder::NeighborBuilder(const Domain& domain, double r_min, double r_max, double skin)
    : m_grid(domain, r_min, r_max, skin), m_skin(skin) {}

void NeighborBuilder::build(std::span<const Vec3> x, std::span<const double> r,
                            NeighborList::Kind kind, NeighborList& out) {
  const std::size_t n = x.size();
  if (r.size() != n)
    throw std::invalid_argument("NeighborBuilder::build: x and r differ in length");
  m_grid.clear();
  for (std::size_t i = 0; i < n; ++i) m_grid.insert(static_cast<std::uint32_t>(i), x[i], r[i]);

  // Each pair is found once, from its smaller sphere looking into levels of larger-or-equal
  // spheres: a large sphere never scans the many small cells (no ratio³ cost).
  m_pair_i.clear();
  m_pair_j.clear();
  const Domain& domain = m_grid.domain();
  const Vec3 inverse_length = domain.length().cwiseInverse();  // once, not per candidate
  for (std::size_t i = 0; i < n; ++i) {
    const std::size_t level_i = m_grid.level_of(r[i]);
    const Vec3 xi = x[i];
    const double ri = r[i];
    m_grid.for_each_candidate(
        xi, ri, m_skin,
        [&](std::uint32_t j) {
          if (j == i) return;
          // Same level: both would find the pair, keep it from the lower index only.
          if (m_grid.level_of(r[j]) == level_i && j < i) return;
          const double reach = ri + r[j] + m_skin;
          if (domain.minimum_image(x[j] - xi, inverse_length).squaredNorm() < reach * reach) {
            m_pair_i.push_back(static_cast<std::uint32_t>(i));
            m_pair_j.push_back(j);
          }
        },
        /*larger_only=*/true);
  }

  // Counting sort into rows; then each row sorted, so the list is independent of cell order.
  out.kind = kind;
  out.offsets.assign(n + 1, 0);
  const std::size_t pairs = m_pair_i.size();
  for (std::size_t p = 0; p < pairs; ++p) {
    const std::uint32_t a = std::min(m_pair_i[p], m_pair_j[p]);
    const std::uint32_t b = std::max(m_pair_i[p], m_pair_j[p]);
    ++out.offsets[a + 1];
    if (kind == NeighborList::Kind::Full) ++out.offsets[b + 1];
  }
  for (std::size_t i = 0; i < n; ++i) out.offsets[i + 1] += out.offsets[i];
  out.neighbors.resize(out.offsets[n]);
  m_row.assign(out.offsets.begin(), out.offsets.end() - 1);
  for (std::size_t p = 0; p < pairs; ++p) {
    const std::uint32_t a = std::min(m_pair_i[p], m_pair_j[p]);
    const std::uint32_t b = std::max(m_pair_i[p], m_pair_j[p]);
    out.neighbors[m_row[a]++] = b;
    if (kind == NeighborList::Kind::Full) out.neighbors[m_row[b]++] = a;
  }
  for (std::size_t i = 0; i < n; ++i) {
    std::sort(out.neighbors.begin() + out.offsets[i], out.neighbors.begin() + out.offsets[i + 1]);
  }
}

NeighborList build_neighbor_list(const Domain& domain, std::span<const Vec3> x,
                                 std::span<const double> r, double skin, NeighborList::Kind kind) {
  NeighborList list;
  if (x.empty()) return list;
  const auto [lo, hi] = std::minmax_element(r.begin(), r.end());
  NeighborBuilder builder(domain, *lo, *hi, skin);
  builder.build(x, r, kind, list);
  return list;
}

}  // namespace beadpack
