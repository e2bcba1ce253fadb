// Copyright (c) 2026 the beadpack authors
// SPDX-License-Identifier: MIT
#include "core/Invariants.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <sstream>
#include <unordered_map>

#include "core/Errors.hpp"

namespace beadpack {

std::vector<std::string> packing_problems(const Packing& p) {
  std::vector<std::string> problems;
  const std::size_t n = p.x.size();
  if (p.r.size() != n || p.species.size() != n || p.id.size() != n) {
    problems.push_back("array lengths differ (x " + std::to_string(n) + ", r " +
                       std::to_string(p.r.size()) + ", species " +
                       std::to_string(p.species.size()) + ", id " + std::to_string(p.id.size()) +
                       ")");
    return problems;
  }
  const auto& c = p.container;
  // A soft-sphere packing pokes through a wall by a little; more than a tenth of the radius
  // (beyond any sane contact law) is refused, as is a centre outside.
  constexpr double max_wall_poke = 0.1;
  for (std::size_t i = 0; i < n && problems.size() < 20; ++i) {
    const Vec3& x = p.x[i];
    const std::string who = "sphere id " + std::to_string(p.id[i]);
    if (!x.allFinite()) {
      problems.push_back(who + ": position is not finite");
      continue;
    }
    if (!std::isfinite(p.r[i]) || p.r[i] <= 0.0) {
      problems.push_back(who + ": radius " + format_value(p.r[i]) + " must be finite and > 0");
      continue;
    }
    if (p.species[i] >= p.species_names.size()) {
      problems.push_back(who + ": species index " + std::to_string(p.species[i]) + " has no name");
    }
    if (!c.contains(x)) {
      std::ostringstream s;
      s << who << ": centre (" << format_value(x.x()) << ", " << format_value(x.y()) << ", "
        << format_value(x.z()) << ") lies outside the container";
      problems.push_back(s.str());
    } else if (c.wall_overlap(x, p.r[i]) > max_wall_poke * p.r[i]) {
      problems.push_back(who + ": overlaps a wall by " + format_value(c.wall_overlap(x, p.r[i])) +
                         " m, more than a tenth of its radius");
    }
  }
  return problems;
}

void check_packing(const Packing& packing, const std::string& origin) {
  const auto problems = packing_problems(packing);
  if (problems.empty()) return;
  std::string message = origin + ": invalid packing:";
  for (std::size_t k = 0; k < problems.size() && k < 5; ++k) message += "\n  " + problems[k];
  if (problems.size() > 5) message += "\n  ... and more";
  throw InputError(message);
}

namespace {

// A private hashed grid: the overlap checker is the oracle the neighbor builder and every
// packer are tested against, so it deliberately shares no code with src/neighbors.
struct CellKey {
  std::int64_t a, b, c;
  bool operator==(const CellKey&) const = default;
};
struct CellKeyHash {
  std::size_t operator()(const CellKey& k) const {
    return static_cast<std::size_t>(k.a * 73856093LL ^ k.b * 19349663LL ^ k.c * 83492791LL);
  }
};

// Its own minimum image too (round to nearest, by division), not neighbors/Domain's: an
// oracle that shared the formula it checks would share its mistakes.
Vec3 separation(const Packing& p, const Vec3& d) {
  Vec3 s = d;
  if (p.container.shape == Container::Shape::Box) {
    for (int axis = 0; axis < 3; ++axis) {
      if (!p.container.periodic[static_cast<std::size_t>(axis)]) continue;
      const double l = p.container.size[axis];
      s[axis] -= l * std::round(s[axis] / l);
    }
  }
  return s;
}

}  // namespace

std::vector<Overlap> find_overlaps(const Packing& p, double tolerance_rel) {
  std::vector<Overlap> found;
  const std::size_t n = p.size();
  if (n < 2) return found;
  const double cell = 2.0 * p.max_radius();
  const Vec3 lo = p.container.lower();
  std::array<std::int64_t, 3> wrap{0, 0, 0};
  if (p.container.shape == Container::Shape::Box) {
    for (std::size_t axis = 0; axis < 3; ++axis) {
      if (p.container.periodic[axis]) {
        wrap[axis] = std::max<std::int64_t>(
            1,
            static_cast<std::int64_t>(std::floor(p.container.size[static_cast<int>(axis)] / cell)));
      }
    }
  }
  auto key_of = [&](const Vec3& x) {
    std::array<std::int64_t, 3> k{};
    for (std::size_t axis = 0; axis < 3; ++axis) {
      const int a = static_cast<int>(axis);
      k[axis] = static_cast<std::int64_t>(std::floor((x[a] - lo[a]) / cell));
      if (wrap[axis] > 0) {
        const double l = p.container.size[a];
        const double cw = l / static_cast<double>(wrap[axis]);
        const double xw = x[a] - l * std::floor(x[a] / l);
        k[axis] = std::min<std::int64_t>(wrap[axis] - 1, static_cast<std::int64_t>(xw / cw));
      }
    }
    return k;
  };
  std::unordered_map<CellKey, std::vector<std::size_t>, CellKeyHash> cells;
  for (std::size_t i = 0; i < n; ++i) {
    const auto k = key_of(p.x[i]);
    cells[{k[0], k[1], k[2]}].push_back(i);
  }
  for (std::size_t i = 0; i < n; ++i) {
    const auto k = key_of(p.x[i]);
    std::vector<CellKey> visited;
    for (std::int64_t da = -1; da <= 1; ++da)
      for (std::int64_t db = -1; db <= 1; ++db)
        for (std::int64_t dc = -1; dc <= 1; ++dc) {
          std::array<std::int64_t, 3> q{k[0] + da, k[1] + db, k[2] + dc};
          for (std::size_t axis = 0; axis < 3; ++axis) {
            if (wrap[axis] > 0) q[axis] = ((q[axis] % wrap[axis]) + wrap[axis]) % wrap[axis];
          }
          const CellKey key{q[0], q[1], q[2]};
          if (std::find(visited.begin(), visited.end(), key) != visited.end()) continue;
          visited.push_back(key);
          const auto it = cells.find(key);
          if (it == cells.end()) continue;
          for (std::size_t j : it->second) {
            if (j <= i) continue;
            const double dist = separation(p, p.x[j] - p.x[i]).norm();
            const double depth = p.r[i] + p.r[j] - dist;
            const double rel = depth / (2.0 * std::min(p.r[i], p.r[j]));
            if (depth > 0.0 && rel > tolerance_rel) found.push_back({i, j, depth, rel});
          }
        }
  }
  std::sort(found.begin(), found.end(),
            [](const Overlap& a, const Overlap& b) { return a.i != b.i ? a.i < b.i : a.j < b.j; });
  return found;
}

double max_overlap_rel(const Packing& packing) {
  double worst = 0.0;
  for (const auto& o : find_overlaps(packing, 0.0)) worst = std::max(worst, o.relative);
  return worst;
}

double max_wall_overlap_rel(const Packing& packing) {
  double worst = 0.0;
  for (std::size_t i = 0; i < packing.size(); ++i) {
    worst = std::max(
        worst, packing.container.wall_overlap(packing.x[i], packing.r[i]) / (2.0 * packing.r[i]));
  }
  return worst;
}

}  // namespace beadpack
