// Copyright (c) 2026 the beadpack authors
// SPDX-License-Identifier: MIT
#include <algorithm>
#include <catch2/catch.hpp>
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
  Domain d;
  d.lower = Vec3(0, 0, 0);
  d.upper = Vec3(2, 2, 2);
  d.periodic = {true, true, false};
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
