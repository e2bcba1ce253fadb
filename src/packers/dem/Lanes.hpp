// Copyright (c) 2026 the beadpack authors
// SPDX-License-Identifier: MIT
#pragma once

// Number types for the contact laws, which are written once as templates over the number
// type T (ContactLaws.hpp) and run on three kinds of T: double (one contact at a time: the
// wall contacts, the reference kernel), and doubles side by side in one vector register, one
// contact per lane — two in SSE2 (part of every x86-64), four in AVX2 (used only when the CPU
// has it, from functions compiled for it). A lane type's D is GCC's vector type: + − × ÷ and
// comparisons work lane by lane with the same IEEE rounding as scalar code, a comparison
// gives a lane mask, and `mask ? a : b` selects lane by lane. V is a 3-vector of D (x, y and
// z of W vectors); the 3-vector of double is Vec3 (Eigen). No FMA is ever enabled here, so a
// lane gives the scalar code's bits.
//
// What a law may use on T and its 3-vector V3 (= Vec3Of<T>), so that one formula serves all:
// + − × ÷ and comparisons (also with a double on the right), V3 · T and V3 · double,
// a.dot(b), a.squaredNorm(), a.cross(b) (Eigen's names), and the free functions below:
// sqrt_of(x), max_of(x, b), and choose(mask, then, otherwise) and scaled_where(mask, v,
// factor), the branches of the scalar code.
//
// BEADPACK_VECTOR_LANES is 1 where the two- and four-lane kinds exist (x86-64 with SSE2, the
// build's BEADPACK_SIMD on: see core/Cpu.hpp); elsewhere it is 0, only One exists and every
// contact is evaluated one at a time, by the same formulas, so with the same bits.

#include <algorithm>
#include <cmath>
#include <type_traits>

#include "core/Cpu.hpp"
#include "core/Vec3.hpp"

#if BEADPACK_X86_SIMD && defined(__SSE2__)
#define BEADPACK_VECTOR_LANES 1
#include <emmintrin.h>
#else
#define BEADPACK_VECTOR_LANES 0
#endif

#if !defined(__GNUC__)
#error "packers/dem/Lanes.hpp needs GCC or Clang vector extensions"
#endif

// Lane code is always inlined into the kernel that uses it; the four-lane kind only into
// functions compiled for AVX2, so its 32-byte vectors never cross a call: GCC's -Wpsabi note
// never applies, and src/CMakeLists.txt turns it off for beadpack_dem and its users.
// Lambdas handed to lanes::choose, scaled_where and load carry BEADPACK_LANE_LAMBDA for the
// same reason.
#define BEADPACK_LANE_INLINE [[gnu::always_inline]] inline
#define BEADPACK_LANE_LAMBDA __attribute__((always_inline))

namespace beadpack::dem::lanes {

template <class D>
struct V {
  D x, y, z;

  BEADPACK_LANE_INLINE V operator+(const V& o) const { return {x + o.x, y + o.y, z + o.z}; }
  BEADPACK_LANE_INLINE V operator-(const V& o) const { return {x - o.x, y - o.y, z - o.z}; }
  BEADPACK_LANE_INLINE V operator*(D s) const { return {x * s, y * s, z * s}; }
  BEADPACK_LANE_INLINE V operator*(double s) const { return {x * s, y * s, z * s}; }
  // Eigen's names and the order of its 3-vector dot and cross products, so that a law's one
  // formula compiles for Vec3 and for V, and a lane gives the bits of the scalar code.
  BEADPACK_LANE_INLINE D dot(const V& o) const { return x * o.x + y * o.y + z * o.z; }
  BEADPACK_LANE_INLINE D squaredNorm() const { return x * x + y * y + z * z; }
  BEADPACK_LANE_INLINE V cross(const V& o) const {
    return {y * o.z - z * o.y, z * o.x - x * o.z, x * o.y - y * o.x};
  }
};

/// One lane: plain double and Vec3, the reference the others must match bit for bit.
struct One {
  static constexpr int width = 1;
  using D = double;
  BEADPACK_LANE_INLINE static D splat(double a) { return a; }
  BEADPACK_LANE_INLINE static D sqrt(D a) { return std::sqrt(a); }
};

#if BEADPACK_VECTOR_LANES
/// Two lanes, SSE2.
struct Sse2 {
  static constexpr int width = 2;
  using D = double __attribute__((vector_size(16)));
  BEADPACK_LANE_INLINE static D splat(double a) { return D{a, a}; }
  BEADPACK_LANE_INLINE static D sqrt(D a) { return (D)_mm_sqrt_pd((__m128d)a); }
};

/// Four lanes, AVX2. Only ever inlined into a function compiled with target("avx2"), where
/// GCC's generic vector code becomes 256-bit instructions (and the four square roots below
/// one vsqrtpd).
struct Avx2 {
  static constexpr int width = 4;
  using D = double __attribute__((vector_size(32)));
  BEADPACK_LANE_INLINE static D splat(double a) { return D{a, a, a, a}; }
  BEADPACK_LANE_INLINE static D sqrt(D a) {
    return D{__builtin_sqrt(a[0]), __builtin_sqrt(a[1]), __builtin_sqrt(a[2]),
             __builtin_sqrt(a[3])};
  }
};

/// The lane type whose number type is T.
template <class T>
using LaneOf = std::conditional_t<std::is_same_v<T, Sse2::D>, Sse2,
                                  std::conditional_t<std::is_same_v<T, Avx2::D>, Avx2, One>>;
#else
template <class T>
using LaneOf = One;
#endif
/// The 3-vector of T: Vec3 for double, V<T> for a lane vector.
template <class T>
using Vec3Of = std::conditional_t<std::is_same_v<T, double>, Vec3, V<T>>;

/// √x, lane by lane (IEEE, correctly rounded).
template <class T>
BEADPACK_LANE_INLINE T sqrt_of(T x) {
  return LaneOf<T>::sqrt(x);
}

/// std::max(x, b), lane by lane: x < b ? b : x (a NaN stays NaN, −0 stays −0, as in std::max).
template <class T>
BEADPACK_LANE_INLINE T max_of(T x, double b) {
  if constexpr (std::is_same_v<T, double>) {
    return std::max(x, b);
  } else {
    return x < b ? LaneOf<T>::splat(b) : x;
  }
}

/// The scalar code's `if (mask) then() else otherwise()`: one side runs when the mask is a
/// bool; with a lane mask both run and each lane takes its side (pure functions only).
template <class Mask, class Then, class Otherwise>
BEADPACK_LANE_INLINE auto choose(Mask mask, Then&& then, Otherwise&& otherwise) {
  if constexpr (std::is_same_v<Mask, bool>) {
    return mask ? then() : otherwise();
  } else {
    const auto a = then();
    const auto b = otherwise();
    if constexpr (requires { a.x; }) {
      return std::remove_const_t<decltype(a)>{mask ? a.x : b.x, mask ? a.y : b.y, mask ? a.z : b.z};
    } else {
      return mask ? a : b;
    }
  }
}

/// v · factor() where the mask holds, v elsewhere: the scalar code's `if (mask) v *= factor()`.
/// Lanes multiply by a selected factor (1 where the mask fails: v · 1 = v exactly), one
/// select instead of three.
template <class Mask, class V3, class Factor>
BEADPACK_LANE_INLINE V3 scaled_where(Mask mask, const V3& v, Factor&& factor) {
  if constexpr (std::is_same_v<Mask, bool>) {
    return mask ? V3(v * factor()) : v;
  } else {
    using T = decltype(factor());
    return v * (mask ? factor() : LaneOf<T>::splat(1.0));
  }
}

/// Lane l of the result is f(l).
template <class L, class F>
BEADPACK_LANE_INLINE typename L::D load(F&& f) {
  if constexpr (L::width == 1) {
    return f(0);
  } else {
    typename L::D d;
    for (int l = 0; l < L::width; ++l) d[l] = f(l);
    return d;
  }
}
/// Lane l of the result is the vector f(l).
template <class L, class F>
BEADPACK_LANE_INLINE V<typename L::D> load3_lanes(F&& f) {
  V<typename L::D> v;
  for (int l = 0; l < L::width; ++l) {
    const Vec3& a = f(l);
    v.x[l] = a.x();
    v.y[l] = a.y();
    v.z[l] = a.z();
  }
  return v;
}
template <class L, class F>
BEADPACK_LANE_INLINE Vec3Of<typename L::D> load3(F&& f) {
  if constexpr (L::width == 1) {
    return f(0);
  } else {
    return load3_lanes<L>(f);
  }
}
/// Writes lane l of v to f(l).
template <class L, class F>
BEADPACK_LANE_INLINE void store3(const Vec3Of<typename L::D>& v, F&& f) {
  if constexpr (L::width == 1) {
    f(0) = v;
  } else {
    for (int l = 0; l < L::width; ++l) f(l) = Vec3(v.x[l], v.y[l], v.z[l]);
  }
}

}  // namespace beadpack::dem::lanes
