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
  m_grid.bin(x, r);

  // Each pair is found once, from its smaller sphere looking into levels of larger-or-equal
  // spheres: a large sphere never scans the many small cells (no ratio³ cost). Spheres are
  // taken in slot order, so that consecutive queries read the same cells; the rows are
  // sorted below, so the list does not depend on the order pairs are found in.
  const Domain& domain = m_grid.domain();
  const Vec3 inverse_length = domain.length().cwiseInverse();  // once, not per candidate
  const CellGrid::Slots slots = m_grid.slots();
  const double skin = m_skin;
  std::size_t pairs = 0;
  const auto search = [&]<bool periodic>() {
    for (std::size_t level_i = 0; level_i < m_grid.level_count(); ++level_i) {
      const std::size_t end = m_grid.level_begin(level_i + 1);
      for (std::size_t s = m_grid.level_begin(level_i); s < end; ++s) {
        const std::uint32_t i = slots.id[s];
        const Vec3 xi = slots.x[s];
        const double ri = slots.r[s];
        m_grid.for_each_binned_run(
            xi, ri, skin,
            [&](std::size_t level, std::uint32_t begin, std::uint32_t stop) {
              // Same level: the two spheres of a pair within reach find each other (each
              // one's range, r_self + the level's largest radius + skin, covers the pair's
              // reach), so the pair is kept from the lower slot only: the runs start past s.
              if (level == level_i) begin = std::max(begin, static_cast<std::uint32_t>(s + 1));
              if (begin >= stop) return;
              // Room for every candidate of the run, so that each is written and counted
              // only if kept: no branch to mispredict (the distance test is a coin toss).
              if (m_pair_i.size() < pairs + (stop - begin)) {
                const std::size_t room =
                    std::max<std::size_t>(2 * m_pair_i.size(), pairs + (stop - begin) + 4096);
                m_pair_i.resize(room);
                m_pair_j.resize(room);
              }
              std::uint32_t* pair_i = m_pair_i.data();
              std::uint32_t* pair_j = m_pair_j.data();
              for (std::uint32_t t = begin; t < stop; ++t) {
                const double reach = ri + slots.r[t] + skin;
                const Vec3 d = slots.x[t] - xi;
                const double d2 = periodic ? domain.minimum_image(d, inverse_length).squaredNorm()
                                           : d.squaredNorm();
                pair_i[pairs] = i;
                pair_j[pairs] = slots.id[t];
                pairs += d2 < reach * reach ? 1 : 0;
              }
            },
            /*larger_only=*/true);
      }
    }
  };
  if (domain.periodic[0] || domain.periodic[1] || domain.periodic[2]) {
    search.template operator()<true>();
  } else {
    search.template operator()<false>();
  }

  // Counting sort into rows; then each row sorted, so the list is independent of cell order.
  out.kind = kind;
  out.offsets.assign(n + 1, 0);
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
