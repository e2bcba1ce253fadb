// Copyright (c) 2026 the beadpack authors
// SPDX-License-Identifier: MIT
#include <catch2/catch.hpp>
#include <cmath>
#include <set>
#include <utility>

#include "analysis/Contacts.hpp"
#include "analysis/Coordination.hpp"
#include "core/Rng.hpp"
#include "support/Tolerances.hpp"

using namespace beadpack;

namespace {
// A random binary cloud (size ratio 3) in a box, closed or periodic.
Packing cloud(bool periodic, std::uint64_t seed) {
  Packing p;
  p.container = Container::box(Vec3(0.02, 0.02, 0.02), {periodic, periodic, periodic});
  p.species_names = {"L", "S"};
  Rng rng(seed);
  for (int k = 0; k < 600; ++k) {
    const bool small = rng.uniform() < 0.6;
    const double r = small ? rng.uniform(0.35e-3, 0.4e-3) : rng.uniform(1.05e-3, 1.2e-3);
    p.add(Vec3(rng.uniform(0, 0.02), rng.uniform(0, 0.02), rng.uniform(0, 0.02)), r, small ? 1 : 0);
  }
  return p;
}
}  // namespace

TEST_CASE("contacts at a gap equal the brute-force pairs, closed and periodic", "[analysis]") {
  for (bool periodic : {false, true}) {
    const Packing p = cloud(periodic, periodic ? 5 : 6);
    const Domain domain = packing_domain(p);
    const double gap = 30e-6;
    std::set<std::pair<std::uint32_t, std::uint32_t>> expect;
    for (std::uint32_t i = 0; i < p.size(); ++i)
      for (std::uint32_t j = i + 1; j < p.size(); ++j) {
        const double sep = domain.minimum_image(p.x[j] - p.x[i]).norm() - p.r[i] - p.r[j];
        if (sep <= gap) expect.insert({i, j});
      }
    const Contacts c = find_contacts(p, gap);
    std::set<std::pair<std::uint32_t, std::uint32_t>> got;
    for (std::size_t k = 0; k < c.size(); ++k) {
      REQUIRE(c.i[k] < c.j[k]);
      got.insert({c.i[k], c.j[k]});
      REQUIRE((c.exact[k] == 1) ==
              (c.separation[k] <= exact_contact_rel * (p.r[c.i[k]] + p.r[c.j[k]])));
    }
    INFO("periodic " << periodic);
    REQUIRE(got == expect);
    REQUIRE(!expect.empty());
  }
}

TEST_CASE("touching within round-off is an exact contact", "[analysis]") {
  Packing p;
  p.container = Container::box(Vec3(1, 1, 1));
  p.species_names = {"L"};
  p.add(Vec3(0.3, 0.5, 0.5), 0.1, 0);
  p.add(Vec3(0.5 + 1e-12, 0.5, 0.5), 0.1, 0);  // 1e-12 m apart: round-off
  p.add(Vec3(0.7 + 2e-5, 0.5, 0.5), 0.1, 0);   // 20 µm gap
  const Contacts exact = find_contacts(p, 0.0);
  REQUIRE(exact.size() == 1);
  REQUIRE(exact.exact[0] == 1);
  const Contacts gapped = find_contacts(p, 30e-6);
  REQUIRE(gapped.size() == 2);
  const auto counts = contact_counts(p, gapped, true);
  REQUIRE(counts == std::vector<std::uint32_t>{1, 1, 0});
}

TEST_CASE("count statistics: mean, sample sd, histogram", "[analysis]") {
  const CountStats s = count_stats({2, 4, 4, 4, 5, 5, 7, 9});
  REQUIRE(s.n == 8);
  REQUIRE(s.mean == 5.0);
  REQUIRE_THAT(s.sd, Catch::Matchers::WithinRel(std::sqrt(32.0 / 7.0), tol::round_off));
  REQUIRE(s.histogram == std::vector<std::size_t>{0, 0, 1, 0, 3, 2, 0, 1, 0, 1});
  REQUIRE(std::isnan(count_stats({}).mean));
}
