// Copyright (c) 2026 the beadpack authors
// SPDX-License-Identifier: MIT
#include <catch2/catch.hpp>

#include "analysis/Contacts.hpp"
#include "analysis/GraphAdaptor.hpp"
#include "analysis/Network.hpp"
#include "analysis/Windows.hpp"
#include "support/Tolerances.hpp"

using namespace beadpack;

TEST_CASE("components of a small graph", "[analysis]") {
  // 0-1-2 a path, 3-4 an edge, 5 alone.
  const std::vector<std::uint32_t> from{0, 1, 3};
  const std::vector<std::uint32_t> to{1, 2, 4};
  const ComponentLabels c = connected_components(6, from, to);
  REQUIRE(c.count == 3);
  REQUIRE(c.label[0] == c.label[2]);
  REQUIRE(c.label[3] == c.label[4]);
  REQUIRE(c.label[0] != c.label[3]);
  REQUIRE(c.label[5] != c.label[0]);
  // A ring whose shifts add up to one period wraps; a path does not.
  const std::vector<std::uint32_t> ring_from{0, 1, 2};
  const std::vector<std::uint32_t> ring_to{1, 2, 0};
  const ComponentLabels ring = connected_components(3, ring_from, ring_to);
  REQUIRE(wrapping_components(3, ring_from, ring_to, std::vector<std::int32_t>{0, 0, 1}, ring)[0] ==
          1);
  REQUIRE(wrapping_components(3, ring_from, ring_to, std::vector<std::int32_t>{1, 0, -1},
                              ring)[0] == 0);
}

TEST_CASE("a column of spheres spans / the species network sees its own contacts only",
          "[analysis]") {
  Packing p;
  p.container = Container::box(Vec3(0.01, 0.01, 0.02));
  p.species_names = {"L", "S"};
  for (int k = 0; k < 10; ++k) p.add(Vec3(0.005, 0.005, 0.001 + 0.002 * k), 0.001, k == 5 ? 1 : 0);
  const Contacts c = find_contacts(p, 0.0);
  REQUIRE(c.size() == 9);
  const Region sensor = Region::box(Vec3(0, 0, 0.004), Vec3(0.01, 0.01, 0.016));
  const NetworkStats all = compute_network(p, c, std::nullopt, sensor);
  REQUIRE(all.components == 1);
  REQUIRE(all.spans);
  REQUIRE(all.largest_fraction == 1.0);
  // Without the S in the middle the L column breaks in two: neither reaches both ends.
  const NetworkStats ll = compute_network(p, c, 0, sensor);
  REQUIRE(ll.nodes == 9);
  REQUIRE(ll.components == 2);
  REQUIRE_FALSE(ll.spans);
  REQUIRE(ll.size_distribution == std::vector<std::pair<std::size_t, std::size_t>>{{4, 1}, {5, 1}});
  // Windows: per species the type fractions add up to 1.
  const Windows w = compute_windows(p, c, sensor, 15e-6);
  REQUIRE_THAT(w.of(0, 0).fraction + w.of(0, 1).fraction,
               Catch::Matchers::WithinRel(1.0, tol::round_off));
  REQUIRE(w.of(1, 0).fraction == 1.0);
  REQUIRE(w.of(1, 0).count == 2);
}
