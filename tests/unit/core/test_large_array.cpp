// Copyright (c) 2026 the beadpack authors
// SPDX-License-Identifier: MIT
#include <catch2/catch.hpp>
#include <cstdint>
#include <fstream>
#include <sstream>
#include <string>

#include "core/LargeArray.hpp"

using namespace beadpack;

namespace {
bool aligned(const void* p, std::size_t alignment) {
  return reinterpret_cast<std::uintptr_t>(p) % alignment == 0;
}
}  // namespace

TEST_CASE("large arrays start on a cache line, also after growing", "[core]") {
  // The ls packer relies on this for the pool blocks of its long neighbor lists (16
  // indices to a line).
  LargeArray<std::uint32_t> v(3, 7u);
  for (int round = 0; round < 12; ++round) {
    REQUIRE(aligned(v.data(), cache_line_bytes));
    v.resize(v.size() * 3 + 1, static_cast<std::uint32_t>(round));
  }
  REQUIRE(v[0] == 7u);
  REQUIRE(v[2] == 7u);
  REQUIRE(v.back() == 11u);
}

TEST_CASE("large arrays of 2 MiB and more start on a huge page and keep their values", "[core]") {
  LargeArray<double> v(1000, 1.5);
  std::size_t huge_blocks = 0;
  while (v.size() * sizeof(double) < 8 * huge_page_bytes) {
    v.resize(v.size() * 2 + 3, static_cast<double>(v.size()));
    if (v.capacity() * sizeof(double) >= huge_page_bytes) {
      ++huge_blocks;
      REQUIRE(aligned(v.data(), huge_page_bytes));
    }
  }
  REQUIRE(huge_blocks >= 3);
  REQUIRE(v[0] == 1.5);
  REQUIRE(v[999] == 1.5);
  REQUIRE(v[1000] == 1000.0);
  // A block is a whole number of huge pages, so that its last page can be huge too.
  REQUIRE(LargeArrayAllocator<double>::block_bytes(huge_page_bytes / sizeof(double) + 1) ==
          2 * huge_page_bytes);
  REQUIRE(LargeArrayAllocator<double>::block_bytes(10) == 10 * sizeof(double));
}

namespace {
// The VmFlags of the mapping that holds `address` (/proc/self/smaps), or "" when not found.
std::string mapping_flags(const void* address) {
  std::ifstream smaps("/proc/self/smaps");
  const auto where = reinterpret_cast<std::uintptr_t>(address);
  std::string line;
  bool inside = false;
  while (std::getline(smaps, line)) {
    std::uintptr_t from = 0;
    std::uintptr_t to = 0;
    char dash = 0;
    std::istringstream head(line);
    if (head >> std::hex >> from >> dash >> to && dash == '-') {
      inside = from <= where && where < to;
    } else if (inside && line.starts_with("VmFlags:")) {
      return line;
    }
  }
  return "";
}
}  // namespace

TEST_CASE("a large block is advised for huge pages", "[core]") {
  std::ifstream thp("/sys/kernel/mm/transparent_hugepage/enabled");
  if (!thp || !std::ifstream("/proc/self/smaps")) {
    SUCCEED("no transparent huge pages or no /proc on this system: the advice is a no-op");
    return;
  }
  // madvise(MADV_HUGEPAGE) marks the mapping "hg" whatever the THP mode, so this does not
  // depend on the kernel's setting or on free memory.
  LargeArray<char> block(3 * huge_page_bytes);
  const std::string flags = mapping_flags(block.data());
  INFO(flags);
  REQUIRE(flags.find(" hg") != std::string::npos);
  // madvise needs a page-aligned start: a refusal must come back as false, not be ignored.
  REQUIRE_FALSE(advise_huge_pages(block.data() + 1, huge_page_bytes));
}
