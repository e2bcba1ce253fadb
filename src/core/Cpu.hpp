// Copyright (c) 2026 the beadpack authors
// SPDX-License-Identifier: MIT
#pragma once

// What the CPU running the program can do, for the kernels that have an AVX2 form beside
// the x86-64 baseline (dem's pair lanes, ls's contact scan). Each form gives the same bits;
// this only picks the faster one.

namespace beadpack {

/// True when the CPU has AVX2 (asked once).
inline bool cpu_has_avx2() {
  static const bool has = __builtin_cpu_supports("avx2");
  return has;
}

}  // namespace beadpack
