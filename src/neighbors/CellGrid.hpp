// Copyright (c) 2026 the beadpack authors
// SPDX-License-Identifier: MIT
#pragma once

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <span>
#include <vector>

#include "neighbors/Domain.hpp"

namespace beadpack {

/// A multi-level cell grid (one uniform grid per size class, radii binned by factors of two),
/// so that at a size ratio of 3–10 small spheres are found in small cells and large ones in
/// large cells: the work per query stays O(1) instead of growing with ratio³ as a single
/// grid sized for the largest sphere would. Spheres are inserted one at a time (deposition)
/// or all at once (neighbor lists); `clear` keeps the memory, so rebuilding allocates
/// nothing once the grid has reached its size.
class CellGrid {
 public:
  /// `r_min`, `r_max`: the range of radii to be inserted (m); `reach`: the typical extra
  /// distance of a query (skin, gap; m) that the cell edges are sized for.
  CellGrid(const Domain& domain, double r_min, double r_max, double reach);

  const Domain& domain() const { return m_domain; }
  void clear();
  /// Adds sphere `id` (ids are small integers; memory grows to the largest id). An id is
  /// inserted at most once until it is removed or the grid is cleared. A radius above the
  /// constructor's `r_max` goes to the largest level, and queries must then add the excess
  /// to their `reach`.
  void insert(std::uint32_t id, const Vec3& x, double radius);
  /// Takes out sphere `id` (inserted before), so that it can be inserted again where it has
  /// moved; O(spheres in its cell). logic_error when `id` is not in the grid.
  void remove(std::uint32_t id);
  std::size_t size() const { return m_count; }
  /// The largest radius the grid was built for (the constructor's `r_max`).
  double r_max() const { return m_r_max; }
  std::size_t level_count() const { return m_levels.size(); }
  /// The level a sphere of this radius goes to (0 holds the largest spheres).
  std::size_t level_of(double radius) const;

  /// Which sphere is in which cell, in the order a query visits them: a checkpoint's copy.
  struct Contents {
    std::vector<std::vector<std::int32_t>> heads;  ///< per level, the first sphere of each cell
    std::vector<std::size_t> populations;          ///< per level
    std::vector<std::int32_t> next;                ///< per id, the next sphere in its cell
    std::vector<std::uint32_t> cell_of;
    std::vector<std::uint8_t> level_of;
    std::size_t count = 0;
  };
  Contents contents() const;
  /// Puts back what contents() gave, into a grid built with the same domain, radii and
  /// reach: its queries then visit the same spheres in the same order. invalid_argument
  /// when the contents do not fit this grid's levels and cells.
  void restore(Contents contents);

  /// Calls `visit(j)` for every inserted sphere j that may lie within `radius + r_j + reach`
  /// of `x` (a superset: the caller measures the distance, with `domain().minimum_image`),
  /// for r_j up to the constructor's `r_max` plus `reach`.
  /// With `larger_only`, only levels holding spheres at least as large as `radius`'s level.
  template <class Visit>
  void for_each_candidate(const Vec3& x, double radius, double reach, Visit&& visit,
                          bool larger_only = false) const {
    for_each_row(x, radius, reach, larger_only, /*binned=*/false,
                 [&](std::size_t level, std::size_t row, int from, int to, bool all) {
                   const Level& g = m_levels[level];
                   for (int i = from; i <= to; ++i) {
                     const int ci = all ? i : wrap(i, g.n[0], 0);
                     for (std::int32_t id = g.head[row + static_cast<std::size_t>(ci)]; id >= 0;
                          id = m_next[static_cast<std::size_t>(id)]) {
                       visit(static_cast<std::uint32_t>(id));
                     }
                   }
                 });
  }

  /// Bulk mode, for neighbor lists: bins all spheres at once by a counting sort, so that each
  /// cell's spheres, with copies of their centres and radii, lie next to each other in
  /// memory, and a row of cells is one run of slots. A query then streams through arrays
  /// instead of chasing one link per sphere (the neighbor-list build was a third of a binary
  /// pour's time with the linked cells). The bins are
  /// apart from what insert() holds: bin() empties that, and the bins last until the next
  /// bin(). Within a cell the slots keep the ids' order. Binned queries reach as far as each
  /// level's largest binned radius needs, so a radius above `r_max` is found without extra
  /// reach. invalid_argument when a position is not finite, a radius is negative or not
  /// finite, or x and r differ in length.
  void bin(std::span<const Vec3> x, std::span<const double> r);
  /// The binned spheres, slot by slot (valid until the next bin()).
  struct Slots {
    const std::uint32_t* id;
    const Vec3* x;
    const double* r;
  };
  Slots slots() const { return {m_slot_id.data(), m_slot_x.data(), m_slot_r.data()}; }
  std::size_t slot_count() const { return m_slot_id.size(); }
  /// The level each slot's sphere is binned in: slots [level_begin(l), level_begin(l + 1)).
  std::size_t level_begin(std::size_t level) const {
    return level < m_levels.size() && !m_levels[level].bin_start.empty()
               ? m_levels[level].bin_start.front()
               : m_slot_id.size();
  }

  /// The binned counterpart of for_each_candidate: calls `visit(level, begin, end)` for runs
  /// of slots [begin, end) that hold every binned sphere j that may lie within
  /// `radius + r_j + reach` of `x`.
  template <class Visit>
  void for_each_binned_run(const Vec3& x, double radius, double reach, Visit&& visit,
                           bool larger_only = false) const {
    for_each_row(x, radius, reach, larger_only, /*binned=*/true,
                 [&](std::size_t level, std::size_t row, int from, int to, bool all) {
                   const Level& g = m_levels[level];
                   const std::uint32_t* start = g.bin_start.data() + row;
                   const int n = g.n[0];
                   // Consecutive cells of a row are consecutive slots: one run, or two where
                   // a periodic row wraps past its last cell (`from` is within [0, n) then).
                   if (all || to < n) {
                     visit(level, start[from], start[to + 1]);
                   } else {
                     visit(level, start[from], start[n]);
                     visit(level, start[0], start[to - n + 1]);
                   }
                 });
  }

 private:
  struct Level {
    double r_hi = 0.0;  ///< largest radius this level holds, m
    std::array<double, 3> inverse_edge{};
    std::array<int, 3> n{};
    std::vector<std::int32_t> head;
    std::size_t population = 0;
    // Bulk mode: cell c's slots are [bin_start[c], bin_start[c + 1]), absolute slot indices.
    std::vector<std::uint32_t> bin_start;
    std::vector<std::uint32_t> bin_cursor;
    std::size_t bin_population = 0;
    double bin_r_max = 0.0;     ///< largest radius binned here, m
    double query_margin = 0.0;  ///< 1e-9 of a cell edge, m: see for_each_row
  };

  // The cells a query can reach, level by level and row by row (a row: fixed y and z, cells
  // along x from `from` to `to`, unwrapped; `all` when the row is the whole periodic axis):
  // the one walk both query modes share. `row` is the flat index of the row's cell 0.
  template <class RowVisit>
  void for_each_row(const Vec3& x, double radius, double reach, bool larger_only, bool binned,
                    RowVisit&& row_visit) const {
    const std::size_t last = larger_only ? level_of(radius) : m_levels.size() - 1;
    for (std::size_t level = 0; level <= last; ++level) {
      const Level& g = m_levels[level];
      if ((binned ? g.bin_population : g.population) == 0) continue;
      // The bins know their largest radius; the linked cells only their level's bound. Where
      // no slack is left (r_j at that radius), rounding in a cell index could drop a sphere
      // at a cell boundary whose distance is within ulps of its reach: a margin of 1e-9 of a
      // cell (far above the rounding of any coordinate) keeps every query a superset.
      const double range = radius + (binned ? g.bin_r_max : g.r_hi) + reach + g.query_margin;
      std::array<int, 3> from{};
      std::array<int, 3> to{};
      bool all[3] = {false, false, false};
      for (int a = 0; a < 3; ++a) {
        const auto ua = static_cast<std::size_t>(a);
        const double rel_lo = (x[a] - range - m_domain.lower[a]) * g.inverse_edge[ua];
        const double rel_hi = (x[a] + range - m_domain.lower[a]) * g.inverse_edge[ua];
        int lo = static_cast<int>(std::floor(rel_lo));
        int hi = static_cast<int>(std::floor(rel_hi));
        if (m_domain.periodic[ua]) {
          if (hi - lo + 1 >= g.n[ua]) {
            all[a] = true;
            lo = 0;
            hi = g.n[ua] - 1;
          } else {
            // Bring lo into [0, n) so that every index of the range is within one shift.
            const int periods = (lo >= 0 ? lo : lo - g.n[ua] + 1) / g.n[ua];
            lo -= periods * g.n[ua];
            hi -= periods * g.n[ua];
          }
        } else {
          lo = std::clamp(lo, 0, g.n[ua] - 1);
          hi = std::clamp(hi, 0, g.n[ua] - 1);
        }
        from[ua] = lo;
        to[ua] = hi;
      }
      // z outermost, x innermost: cells are laid out x-fastest, so the inner loop walks
      // neighboring memory.
      for (int k = from[2]; k <= to[2]; ++k) {
        const int ck = all[2] ? k : wrap(k, g.n[2], 2);
        for (int j = from[1]; j <= to[1]; ++j) {
          const int cj = all[1] ? j : wrap(j, g.n[1], 1);
          const std::size_t row = (static_cast<std::size_t>(ck) * static_cast<std::size_t>(g.n[1]) +
                                   static_cast<std::size_t>(cj)) *
                                  static_cast<std::size_t>(g.n[0]);
          row_visit(level, row, from[0], to[0], all[0]);
        }
      }
    }
  }

  // Query ranges span less than one period here (wider ones take every cell), so one
  // compare-and-shift replaces a division.
  int wrap(int index, int n, int axis) const {
    if (!m_domain.periodic[static_cast<std::size_t>(axis)]) return index;
    if (index < 0) return index + n;
    return index >= n ? index - n : index;
  }
  std::size_t cell_of(const Level& g, const Vec3& x) const;

  Domain m_domain;
  double m_r_max = 0.0;
  std::vector<Level> m_levels;
  std::vector<std::int32_t> m_next;
  std::vector<std::uint32_t> m_cell_of;  // where each id was inserted, for remove
  std::vector<std::uint8_t> m_level_of;
  std::size_t m_count = 0;
  // Bulk mode (bin): per sphere its level and cell, per slot the sphere's id, centre, radius.
  std::vector<std::uint8_t> m_bin_level;
  std::vector<std::uint32_t> m_bin_cell;
  std::vector<std::uint32_t> m_slot_id;
  std::vector<Vec3> m_slot_x;
  std::vector<double> m_slot_r;
};

}  // namespace beadpack
