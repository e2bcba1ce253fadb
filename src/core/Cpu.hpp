// Copyright (c) 2026 the beadpack authors
// SPDX-License-Identifier: MIT
#pragma once

// What the CPU running the program can do, for the kernels that have an AVX2 form beside
// the x86-64 baseline (dem's pair lanes, ls's contact scan). Each form gives the same bits;
// this only picks the faster one.
//
// BEADPACK_X86_SIMD is 1 where those x86 forms are compiled: on x86-64, unless the build
// turns them off (CMake option BEADPACK_SIMD=OFF defines BEADPACK_SIMD=0, as if on a machine
// without SSE2 or AVX2). Elsewhere (aarch64) only the portable forms exist.

#if !defined(BEADPACK_SIMD)
#define BEADPACK_SIMD 1
#endif
#if BEADPACK_SIMD && defined(__x86_64__)
#define BEADPACK_X86_SIMD 1
#else
#define BEADPACK_X86_SIMD 0
#endif

namespace beadpack {

/// True when the CPU has AVX2 (asked once) and the build has the AVX2 forms.
inline bool cpu_has_avx2() {
#if BEADPACK_X86_SIMD
  static const bool has = __builtin_cpu_supports("avx2");
  return has;
#else
  return false;
#endif
}

}  // namespace beadpack
