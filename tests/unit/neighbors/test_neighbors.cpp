// Copyright (c) 2026 the beadpack authors
// SPDX-License-Identifier: MIT
#include <algorithm>
#include <catch2/catch.hpp>
#include <limits>
#include <set>
#include <stdexcept>
#include <utility>

#include "core/Rng.hpp"
#include "neighbors/NeighborList.hpp"

using namespace beadpack;

namespace {
// The oracle: all pairs by brute force.
std::set<std::pair<std::uint32_t, std::uint32_t>> brute_pairs(const Domain& domain,
                                                              const std::vector<Vec3>& x,
                                                              const std::vector<double>& r,
                                                              double skin) {
  std::set<std::pair<std::uint32_t, std::uint32_t>> pairs;
  for (std::uint32_t i = 0; i < x.size(); ++i)
    for (std::uint32_t j = i + 1; j < x.size(); ++j) {
      const double reach = r[i] + r[j] + skin;
      if (domain.minimum_image(x[j] - x[i]).squaredNorm() < reach * reach) pairs.insert({i, j});
    }
  return pairs;
}

void random_spheres(Rng& rng, const Domain& d, std::size_t n, double r_small, double r_large,
                    double large_share, std::vector<Vec3>& x, std::vector<double>& r) {
  for (std::size_t i = 0; i < n; ++i) {
    x.emplace_back(rng.uniform(d.lower.x(), d.upper.x()), rng.uniform(d.lower.y(), d.upper.y()),
                   rng.uniform(d.lower.z(), d.upper.z()));
    r.push_back(rng.uniform() < large_share ? r_large : r_small * rng.uniform(0.8, 1.0));
  }
}
// A domain from the origin to `upper`, periodic on x and y, closed on z.
Domain periodic_xy(const Vec3& upper) {
  Domain d;
  d.lower = Vec3(0, 0, 0);
  d.upper = upper;
  d.periodic = {true, true, false};
  return d;
}
}  // namespace

TEST_CASE("neighbor lists equal brute force, closed and periodic, size ratio 10", "[neighbors]") {
  for (bool periodic : {false, true}) {
    Domain d;
    d.lower = Vec3(-1, -1, 0);
    d.upper = Vec3(1, 1.5, 3);
    d.periodic = {periodic, periodic, false};
    Rng rng(periodic ? 11 : 12);
    std::vector<Vec3> x;
    std::vector<double> r;
    random_spheres(rng, d, 1500, 0.02, 0.2, 0.05, x, r);
    const double skin = 0.01;
    const auto expected = brute_pairs(d, x, r, skin);
    REQUIRE(expected.size() > 100);  // the test must exercise real pairs

    const auto half = build_neighbor_list(d, x, r, skin, NeighborList::Kind::Half);
    std::set<std::pair<std::uint32_t, std::uint32_t>> got;
    for (std::uint32_t i = 0; i < x.size(); ++i)
      for (auto j : half.of(i)) {
        REQUIRE(j > i);
        got.insert({i, j});
      }
    REQUIRE(half.entry_count() == expected.size());  // no duplicates
    REQUIRE(got == expected);

    if (periodic) {
      // Positions several periods away (unwrapped trajectories) give the same pairs.
      auto shifted = x;
      for (std::size_t i = 0; i < shifted.size(); i += 2) {
        shifted[i].x() += (i % 4 == 0 ? 3.0 : -2.0) * (d.upper.x() - d.lower.x());
        shifted[i].y() -= 5.0 * (d.upper.y() - d.lower.y());
      }
      const auto moved = build_neighbor_list(d, shifted, r, skin, NeighborList::Kind::Half);
      REQUIRE(moved.neighbors == half.neighbors);
      REQUIRE(moved.offsets == half.offsets);
    }

    const auto full = build_neighbor_list(d, x, r, skin, NeighborList::Kind::Full);
    REQUIRE(full.entry_count() == 2 * expected.size());
    for (std::uint32_t i = 0; i < x.size(); ++i) {
      const auto row = full.of(i);
      REQUIRE(std::is_sorted(row.begin(), row.end()));
      for (auto j : row) REQUIRE(expected.count({std::min(i, j), std::max(i, j)}) == 1);
    }
  }
}

TEST_CASE("spheres outside a closed domain are still found", "[neighbors]") {
  Domain d;
  d.lower = Vec3(0, 0, 0);
  d.upper = Vec3(1, 1, 1);
  std::vector<Vec3> x{Vec3(0.5, 0.5, 1.30), Vec3(0.5, 0.5, 1.45), Vec3(-0.2, 0.5, 0.5)};
  std::vector<double> r{0.1, 0.1, 0.1};
  const auto list = build_neighbor_list(d, x, r, 0.0);
  REQUIRE(list.entry_count() == 1);
  REQUIRE(list.of(0).size() == 1);
  REQUIRE(list.of(0)[0] == 1);
}

TEST_CASE("incremental grid queries find every sphere within reach", "[neighbors]") {
  Domain d;
  d.lower = Vec3(0, 0, 0);
  d.upper = Vec3(2, 2, 2);
  CellGrid grid(d, 0.01, 0.1, 0.0);
  Rng rng(5);
  std::vector<Vec3> x;
  std::vector<double> r;
  random_spheres(rng, d, 800, 0.03, 0.1, 0.2, x, r);
  for (std::uint32_t i = 0; i < x.size(); ++i) grid.insert(i, x[i], r[i]);
  for (int q = 0; q < 200; ++q) {
    const Vec3 p(rng.uniform(0, 2), rng.uniform(0, 2), rng.uniform(0, 2));
    const double rp = rng.uniform(0.01, 0.3);
    std::set<std::uint32_t> found;
    grid.for_each_candidate(p, rp, 0.05, [&](std::uint32_t j) { found.insert(j); });
    for (std::uint32_t j = 0; j < x.size(); ++j) {
      if ((x[j] - p).norm() < rp + r[j] + 0.05) REQUIRE(found.count(j) == 1);
    }
  }
}

TEST_CASE("grid entries moved by remove and insert are found where they are now, and only there",
          "[neighbors]") {
  // The ls renewals move one neighborhood at a time (remove, then insert at its new
  // centre). After many moves — some by whole periods, which floor into a cell by rounding —
  // every query must find each sphere at its present position and never a removed one.
  const Domain d = periodic_xy(Vec3(2, 2, 2));
  CellGrid grid(d, 0.02, 0.1, 0.0);
  Rng rng(8);
  std::vector<Vec3> x;
  std::vector<double> r;
  random_spheres(rng, d, 600, 0.03, 0.1, 0.2, x, r);
  for (std::uint32_t i = 0; i < x.size(); ++i) grid.insert(i, x[i], r[i]);
  std::vector<bool> present(x.size(), true);
  for (int step = 0; step < 3000; ++step) {
    const auto i = static_cast<std::uint32_t>(rng.below(x.size()));
    if (present[i]) grid.remove(i);
    if (rng.uniform() < 0.1) {
      present[i] = false;  // stays out
      continue;
    }
    x[i] += Vec3(rng.uniform(-0.2, 0.2), rng.uniform(-0.2, 0.2), rng.uniform(-0.2, 0.2));
    if (step % 7 == 0) x[i].x() += 2.0;  // a whole period: the same place
    r[i] = std::min(0.1, r[i] * rng.uniform(0.95, 1.1));
    grid.insert(i, x[i], r[i]);
    present[i] = true;
  }
  std::size_t count = 0;
  for (bool p : present) count += p ? 1 : 0;
  REQUIRE(grid.size() == count);
  REQUIRE(count < x.size());  // some were left out
  for (int q = 0; q < 300; ++q) {
    const Vec3 p(rng.uniform(0, 2), rng.uniform(0, 2), rng.uniform(0, 2));
    const double rp = rng.uniform(0.01, 0.2);
    std::set<std::uint32_t> found;
    grid.for_each_candidate(p, rp, 0.0, [&](std::uint32_t j) {
      REQUIRE(present[j]);
      REQUIRE(found.insert(j).second);  // each sphere once
    });
    for (std::uint32_t j = 0; j < x.size(); ++j) {
      if (present[j] && d.minimum_image(x[j] - p).norm() < rp + r[j]) REQUIRE(found.count(j) == 1);
    }
  }
  const auto absent = static_cast<std::uint32_t>(std::find(present.begin(), present.end(), false) -
                                                 present.begin());
  REQUIRE_THROWS_AS(grid.remove(absent), std::logic_error);
}

TEST_CASE("binned runs hold every sphere within reach once, across wrapped and whole rows",
          "[neighbors]") {
  // x periodic and narrow (3 large cells: a query of a large sphere takes the whole row, a
  // small one's row may wrap past the last cell into two runs), y periodic and wide, z closed
  // with spheres outside it (kept in the edge cells).
  const Domain d = periodic_xy(Vec3(0.7, 2, 1));
  CellGrid grid(d, 0.01, 0.1, 0.02);
  Rng rng(21);
  std::vector<Vec3> x;
  std::vector<double> r;
  random_spheres(rng, d, 900, 0.03, 0.1, 0.2, x, r);
  x[0].z() = 1.05;
  x[1].z() = -0.04;
  // Grid state from insert() must not leak into the bins (bin empties it).
  for (std::uint32_t i = 0; i < 50; ++i) grid.insert(i, x[i], r[i]);
  grid.bin(x, r);
  REQUIRE(grid.size() == 0);
  REQUIRE(grid.slot_count() == x.size());
  const CellGrid::Slots slots = grid.slots();
  // Every sphere sits in exactly one slot, with its own centre and radius.
  std::vector<int> seen(x.size(), 0);
  for (std::size_t s = 0; s < grid.slot_count(); ++s) {
    ++seen[slots.id[s]];
    REQUIRE(slots.x[s] == x[slots.id[s]]);
    REQUIRE(slots.r[s] == r[slots.id[s]]);
  }
  REQUIRE(std::all_of(seen.begin(), seen.end(), [](int c) { return c == 1; }));
  bool whole_row = false;
  bool two_runs = false;
  for (int q = 0; q < 400; ++q) {
    const Vec3 p(rng.uniform(0, 0.7), rng.uniform(0, 2), rng.uniform(-0.05, 1.05));
    const double rp = rng.uniform(0.01, 0.2);
    std::set<std::uint32_t> found;
    grid.for_each_binned_run(p, rp, 0.02, [&](std::size_t level, std::uint32_t b, std::uint32_t e) {
      REQUIRE(b <= e);
      REQUIRE(b >= grid.level_begin(level));
      REQUIRE(e <= grid.level_begin(level + 1));
      for (std::uint32_t t = b; t < e; ++t) REQUIRE(found.insert(slots.id[t]).second);  // once
    });
    for (std::uint32_t j = 0; j < x.size(); ++j) {
      if (d.minimum_image(x[j] - p).norm() < rp + r[j] + 0.02) REQUIRE(found.count(j) == 1);
    }
    // A guard on the inputs, not the code: the queries must include both row cases, or a
    // break in either would go unseen. Largest level: 3 cells of 0.233 on x, so a range of at
    // least one cell each side takes the whole row. Level 2 (radii up to 0.025, cells of
    // about 0.07; it holds the smallest spheres, 0.024-0.025): a range across x = 0 or 0.7
    // wraps into two runs.
    whole_row = whole_row || rp + 0.1 + 0.02 >= 0.7 / 3.0;
    const double range_small = rp + 0.025 + 0.02;
    two_runs = two_runs || p.x() < range_small || p.x() + range_small >= 0.7;
  }
  REQUIRE(whole_row);
  REQUIRE(two_runs);
  std::vector<double> short_r(x.size() - 1, 0.05);
  REQUIRE_THROWS_AS(grid.bin(x, short_r), std::invalid_argument);
  auto bad = x;
  bad[3].y() = std::numeric_limits<double>::quiet_NaN();
  REQUIRE_THROWS_AS(grid.bin(bad, r), std::invalid_argument);
}
