// Copyright (c) 2026 the beadpack authors
// SPDX-License-Identifier: MIT
#pragma once

// An allocator for the arrays an event loop or a force loop reads at random: every block
// starts on a cache line (the ls packer's neighbor rows are read line by line: a row of 16
// indices is then one line, not two), and a block of 2 MiB or more starts on a 2 MiB boundary,
// is a whole number of 2 MiB pages and asks the kernel for transparent huge pages.
//
// Huge pages because arrays of tens of MB read at random overflow the TLB in 4 KiB pages
// (measured in experiments/ls-notes.md, "Moved from code comments"). Where the kernel has THP
// off (`never`) the advice is ignored: the blocks are still aligned, the results the same.

#include <cstddef>
#include <cstdint>
#include <new>
#include <vector>

namespace beadpack {

inline constexpr std::size_t cache_line_bytes = 64;
inline constexpr std::size_t huge_page_bytes = std::size_t{2} << 20;

/// Asks the kernel to back [data, data + bytes) with transparent huge pages (madvise
/// MADV_HUGEPAGE); `data` must be huge-page aligned. False where the kernel refuses or has no
/// such advice (not Linux): the memory stays usable as it is.
bool advise_huge_pages(void* data, std::size_t bytes) noexcept;

template <class T>
struct LargeArrayAllocator {
  using value_type = T;
  LargeArrayAllocator() = default;
  template <class U>
  LargeArrayAllocator(const LargeArrayAllocator<U>&) noexcept {}

  /// The bytes a block of `n` elements takes: a whole number of huge pages from one huge
  /// page up, as asked otherwise.
  static std::size_t block_bytes(std::size_t n) {
    const std::size_t bytes = n * sizeof(T);
    if (bytes < huge_page_bytes) return bytes;
    return (bytes + huge_page_bytes - 1) / huge_page_bytes * huge_page_bytes;
  }
  static std::align_val_t block_alignment(std::size_t n) {
    constexpr std::size_t line = alignof(T) > cache_line_bytes ? alignof(T) : cache_line_bytes;
    return std::align_val_t{n * sizeof(T) < huge_page_bytes ? line : huge_page_bytes};
  }

  T* allocate(std::size_t n) {
    if (n > (SIZE_MAX - huge_page_bytes) / sizeof(T)) throw std::bad_array_new_length{};
    const std::size_t bytes = block_bytes(n);
    void* p = ::operator new(bytes, block_alignment(n));
    if (bytes >= huge_page_bytes) advise_huge_pages(p, bytes);
    return static_cast<T*>(p);
  }
  void deallocate(T* p, std::size_t n) noexcept { ::operator delete(p, block_alignment(n)); }
  template <class U>
  bool operator==(const LargeArrayAllocator<U>&) const noexcept {
    return true;
  }
};

/// A vector for large, randomly read arrays (see LargeArrayAllocator).
template <class T>
using LargeArray = std::vector<T, LargeArrayAllocator<T>>;

}  // namespace beadpack
