// Copyright (c) 2026 the beadpack authors
// SPDX-License-Identifier: MIT
#include "core/LargeArray.hpp"

#if defined(__linux__)
#include <sys/mman.h>
#endif

namespace beadpack {

bool advise_huge_pages(void* data, std::size_t bytes) noexcept {
#if defined(__linux__) && defined(MADV_HUGEPAGE)
  return ::madvise(data, bytes, MADV_HUGEPAGE) == 0;
#else
  (void)data;
  (void)bytes;
  return false;
#endif
}

}  // namespace beadpack
