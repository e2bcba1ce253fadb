// Copyright (c) 2026 the beadpack authors
// SPDX-License-Identifier: MIT
#include "neighbors/CellGrid.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <utility>

namespace beadpack {

namespace {
// Levels hold radii in (r_hi/2, r_hi]: within a level the size spread is at most 2, so a cell
// holds O(1) spheres of its level. Eight levels cover a size ratio of 256.
constexpr std::size_t max_levels = 8;
// A level never gets more cells than this (memory); past it the cells grow instead.
constexpr double max_cells_per_level = 1 << 24;
}  // namespace

CellGrid::CellGrid(const Domain& domain, double r_min, double r_max, double reach)
    : m_domain(domain), m_r_max(r_max) {
  if (!(r_min > 0.0) || !(r_max >= r_min) || !(reach >= 0.0)) {
    throw std::invalid_argument("CellGrid: need 0 < r_min <= r_max and reach >= 0");
  }
  std::size_t levels = 1;
  while (levels < max_levels && r_max / std::pow(2.0, static_cast<double>(levels)) >= r_min)
    ++levels;
  const Vec3 length = domain.length();
  for (std::size_t l = 0; l < levels; ++l) {
    Level g;
    g.r_hi = r_max / std::pow(2.0, static_cast<double>(l));
    double edge = 2.0 * g.r_hi + reach;
    // Enlarge cells until the level fits the memory cap.
    for (;;) {
      double cells = 1.0;
      for (int a = 0; a < 3; ++a) cells *= std::max(1.0, std::floor(length[a] / edge));
      if (cells <= max_cells_per_level) break;
      edge *= 1.26;
    }
    std::size_t total = 1;
    for (int a = 0; a < 3; ++a) {
      const auto ua = static_cast<std::size_t>(a);
      g.n[ua] = std::max(1, static_cast<int>(std::floor(length[a] / edge)));
      // Periodic axes need cells that tile the period exactly; closed axes keep the edge.
      const double e = m_domain.periodic[ua] ? length[a] / g.n[ua] : edge;
      if (!m_domain.periodic[ua])
        g.n[ua] = std::max(1, static_cast<int>(std::ceil(length[a] / edge)));
      g.inverse_edge[ua] = 1.0 / e;
      total *= static_cast<std::size_t>(g.n[ua]);
    }
    g.query_margin = 1e-9 / g.inverse_edge[0];  // once per level, not per query
    g.head.assign(total, -1);
    m_levels.push_back(std::move(g));
  }
}

void CellGrid::clear() {
  for (auto& g : m_levels) {
    if (g.population == 0) continue;
    std::fill(g.head.begin(), g.head.end(), -1);
    g.population = 0;
  }
  m_count = 0;
}

std::size_t CellGrid::level_of(double radius) const {
  std::size_t level = 0;
  double hi = m_r_max;
  while (level + 1 < m_levels.size() && radius <= 0.5 * hi) {
    hi *= 0.5;
    ++level;
  }
  return level;
}

std::size_t CellGrid::cell_of(const Level& g, const Vec3& x) const {
  std::array<int, 3> c{};
  for (int a = 0; a < 3; ++a) {
    const auto ua = static_cast<std::size_t>(a);
    int i = static_cast<int>(std::floor((x[a] - m_domain.lower[a]) * g.inverse_edge[ua]));
    if (m_domain.periodic[ua]) {
      // A position may lie any number of periods away (unwrapped input): full modulo.
      i %= g.n[ua];
      if (i < 0) i += g.n[ua];
    } else {
      i = std::clamp(i, 0, g.n[ua] - 1);
    }
    c[ua] = i;
  }
  return (static_cast<std::size_t>(c[2]) * static_cast<std::size_t>(g.n[1]) +
          static_cast<std::size_t>(c[1])) *
             static_cast<std::size_t>(g.n[0]) +
         static_cast<std::size_t>(c[0]);
}

void CellGrid::insert(std::uint32_t id, const Vec3& x, double radius) {
  if (!x.allFinite()) throw std::invalid_argument("CellGrid::insert: position is not finite");
  const std::size_t level = level_of(radius);
  Level& g = m_levels[level];
  if (id >= m_next.size()) {
    m_next.resize(static_cast<std::size_t>(id) + 1, -1);
    m_cell_of.resize(m_next.size(), 0);
    m_level_of.resize(m_next.size(), 0);
  }
  const std::size_t cell = cell_of(g, x);
  m_next[id] = g.head[cell];
  g.head[cell] = static_cast<std::int32_t>(id);
  m_cell_of[id] = static_cast<std::uint32_t>(cell);
  m_level_of[id] = static_cast<std::uint8_t>(level);
  ++g.population;
  ++m_count;
}

void CellGrid::bin(std::span<const Vec3> x, std::span<const double> r) {
  const std::size_t n = x.size();
  if (r.size() != n) throw std::invalid_argument("CellGrid::bin: x and r differ in length");
  if (n > std::numeric_limits<std::uint32_t>::max())
    throw std::invalid_argument("CellGrid::bin: more spheres than 32-bit ids");
  clear();
  m_bin_level.resize(n);
  m_bin_cell.resize(n);
  for (Level& g : m_levels) {
    g.bin_start.assign(g.head.size() + 1, 0);
    g.bin_population = 0;
    g.bin_r_max = 0.0;
  }
  // Count per cell (into start[c + 1]), then prefix sums over the levels in turn.
  for (std::size_t i = 0; i < n; ++i) {
    if (!x[i].allFinite()) throw std::invalid_argument("CellGrid::bin: position is not finite");
    // A radius reaches into every query of its level (bin_r_max): NaN or inf would poison them.
    if (!(r[i] >= 0.0) || !std::isfinite(r[i]))
      throw std::invalid_argument("CellGrid::bin: radius is negative or not finite");
    const std::size_t level = level_of(r[i]);
    Level& g = m_levels[level];
    const std::size_t cell = cell_of(g, x[i]);
    m_bin_level[i] = static_cast<std::uint8_t>(level);
    m_bin_cell[i] = static_cast<std::uint32_t>(cell);
    ++g.bin_start[cell + 1];
    ++g.bin_population;
    g.bin_r_max = std::max(g.bin_r_max, r[i]);
  }
  std::uint32_t base = 0;
  for (Level& g : m_levels) {
    g.bin_start[0] = base;
    for (std::size_t c = 0; c + 1 < g.bin_start.size(); ++c) g.bin_start[c + 1] += g.bin_start[c];
    base = g.bin_start.back();
    g.bin_cursor.assign(g.bin_start.begin(), g.bin_start.end() - 1);
  }
  m_slot_id.resize(n);
  m_slot_x.resize(n);
  m_slot_r.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    const std::uint32_t slot = m_levels[m_bin_level[i]].bin_cursor[m_bin_cell[i]]++;
    m_slot_id[slot] = static_cast<std::uint32_t>(i);
    m_slot_x[slot] = x[i];
    m_slot_r[slot] = r[i];
  }
}

CellGrid::Contents CellGrid::contents() const {
  Contents c;
  for (const Level& g : m_levels) {
    c.heads.push_back(g.head);
    c.populations.push_back(g.population);
  }
  c.next = m_next;
  c.cell_of = m_cell_of;
  c.level_of = m_level_of;
  c.count = m_count;
  return c;
}

void CellGrid::restore(Contents c) {
  const std::size_t ids = c.next.size();
  bool fits = c.heads.size() == m_levels.size() && c.populations.size() == m_levels.size() &&
              c.cell_of.size() == ids && c.level_of.size() == ids;
  const auto id_ok = [&](std::int32_t id) {
    return id >= -1 && id < static_cast<std::int64_t>(ids);
  };
  for (std::size_t l = 0; fits && l < m_levels.size(); ++l) {
    fits = c.heads[l].size() == m_levels[l].head.size();
    for (std::size_t k = 0; fits && k < c.heads[l].size(); ++k) fits = id_ok(c.heads[l][k]);
  }
  for (std::size_t id = 0; fits && id < ids; ++id) {
    fits = id_ok(c.next[id]) && c.level_of[id] < m_levels.size() &&
           c.cell_of[id] < m_levels[c.level_of[id]].head.size();
  }
  if (!fits) throw std::invalid_argument("CellGrid::restore: contents of another grid");
  for (std::size_t l = 0; l < m_levels.size(); ++l) {
    m_levels[l].head = std::move(c.heads[l]);
    m_levels[l].population = c.populations[l];
  }
  m_next = std::move(c.next);
  m_cell_of = std::move(c.cell_of);
  m_level_of = std::move(c.level_of);
  m_count = c.count;
}

void CellGrid::remove(std::uint32_t id) {
  // The cell is the one recorded at insertion, not recomputed from a position: a position
  // moved by a period may floor into the neighboring cell by one rounding.
  if (id >= m_next.size()) throw std::logic_error("CellGrid::remove: id was never inserted");
  Level& g = m_levels[m_level_of[id]];
  std::int32_t* link = &g.head[m_cell_of[id]];
  while (*link != static_cast<std::int32_t>(id)) {
    if (*link < 0) throw std::logic_error("CellGrid::remove: id is not in the grid");
    link = &m_next[static_cast<std::size_t>(*link)];
  }
  *link = m_next[id];
  m_next[id] = -1;
  --g.population;
  --m_count;
}

}  // namespace beadpack
