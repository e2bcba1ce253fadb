// Copyright (c) 2026 the beadpack authors
// SPDX-License-Identifier: MIT
#include <catch2/catch.hpp>
#include <cstdint>
#include <vector>

#include "core/CacheAligned.hpp"

using namespace beadpack;

TEST_CASE("cache-aligned vectors start on a cache line, also after growing", "[core]") {
  // The ls packer relies on this for the pool blocks of its long neighbour lists (16
  // indices to a line).
  std::vector<std::uint32_t, CacheAlignedAllocator<std::uint32_t>> v(3, 7u);
  for (int round = 0; round < 12; ++round) {
    REQUIRE(reinterpret_cast<std::uintptr_t>(v.data()) % cache_line_bytes == 0);
    v.resize(v.size() * 3 + 1, static_cast<std::uint32_t>(round));
  }
  REQUIRE(v[0] == 7u);
  REQUIRE(v[2] == 7u);
  REQUIRE(v.back() == 11u);
}
