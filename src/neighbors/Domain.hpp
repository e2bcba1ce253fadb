// Copyright (c) 2026 the beadpack authors
// SPDX-License-Identifier: MIT
#pragma once

#include <array>
#include <cmath>

#include "core/Container.hpp"
#include "core/Vec3.hpp"

namespace beadpack {

/// The integer nearest `x`, ties to even, without a branch or a libm call (std::round is one;
/// in the LS event loop a pair straddling a periodic face is common, and a mispredicted branch
/// per axis cost more than the collision time): adding and subtracting 1.5·2^52 rounds to an
/// integer in IEEE double arithmetic (valid for |x| < 2^51; the build must not use
/// -ffast-math, which would fold it away). `T` is double or a GCC vector of doubles (the
/// lanes of packers/ls/ContactScan.cpp), the same operations in each.
template <class T>
[[gnu::always_inline]] inline T nearest_integer(T x) {
  constexpr double magic = 6755399441055744.0;  // 1.5·2^52
  return (x + magic) - magic;
}

/// One component of a separation brought to its nearest periodic image, d − L·n with n the
/// integer nearest d·(1/L): the one minimum-image formula (Domain::minimum_image, the LS
/// event loop, the LS contact scan's lanes). An `inverse_length` of 0 leaves d as it is (a
/// non-periodic axis in a lane). Ties (d exactly half a period) go to n even; either image
/// is as near.
template <class T>
[[gnu::always_inline]] inline T nearest_image(T d, double length, double inverse_length) {
  return d - length * nearest_integer(d * inverse_length);
}

/// The axis-aligned region the neighbor search covers, with periodic axes. Spheres outside a
/// non-periodic side are kept in the edge cells, so nothing is ever lost, only slower.
struct Domain {
  Vec3 lower = Vec3::Zero();
  Vec3 upper = Vec3::Ones();
  std::array<bool, 3> periodic{false, false, false};

  /// The bounding box of the container; `headroom` (m) extends it above the top.
  static Domain of(const Container& container, double headroom = 0.0);

  Vec3 length() const { return upper - lower; }

  /// The shortest image of a separation vector on periodic axes.
  Vec3 minimum_image(const Vec3& d) const { return minimum_image(d, length().cwiseInverse()); }
  /// The same with 1/length() given, for a hot loop that keeps it (no division per call).
  Vec3 minimum_image(Vec3 d, const Vec3& inverse_length) const {
    for (int a = 0; a < 3; ++a) {
      if (periodic[static_cast<std::size_t>(a)]) {
        d[a] = nearest_image(d[a], upper[a] - lower[a], inverse_length[a]);
      }
    }
    return d;
  }

  /// The shift by whole periods that brings `x` into the primary cell (0 on the other axes):
  /// wrap(x) = x + wrap_shift(x). Apart, so that what moves with a sphere can move by it too.
  Vec3 wrap_shift(const Vec3& x) const {
    Vec3 shift = Vec3::Zero();
    for (int a = 0; a < 3; ++a) {
      if (periodic[static_cast<std::size_t>(a)]) {
        const double l = upper[a] - lower[a];
        shift[a] = -(l * std::floor((x[a] - lower[a]) / l));
      }
    }
    return shift;
  }

  /// A position brought back into the primary cell on periodic axes.
  Vec3 wrap(Vec3 x) const {
    const Vec3 shift = wrap_shift(x);
    for (int a = 0; a < 3; ++a) {
      if (periodic[static_cast<std::size_t>(a)]) x[a] += shift[a];
    }
    return x;
  }
};

}  // namespace beadpack
