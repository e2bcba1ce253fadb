// Copyright (c) 2026 the beadpack authors
// SPDX-License-Identifier: MIT
#pragma once

#include <array>
#include <cmath>

#include "core/Container.hpp"
#include "core/Vec3.hpp"

namespace beadpack {

/// The axis-aligned region the neighbour search covers, with periodic axes. Spheres outside a
/// non-periodic side are kept in the edge cells, so nothing is ever lost, only slower.
struct Domain {
  Vec3 lower = Vec3::Zero();
  Vec3 upper = Vec3::Ones();
  std::array<bool, 3> periodic{false, false, false};

  /// The bounding box of the container; `headroom` (m) extends it above the top.
  static Domain of(const Container& container, double headroom = 0.0);

  Vec3 length() const { return upper - lower; }

  /// The shortest image of a separation vector on periodic axes.
  Vec3 minimum_image(Vec3 d) const {
    for (int a = 0; a < 3; ++a) {
      if (periodic[static_cast<std::size_t>(a)]) {
        const double l = upper[a] - lower[a];
        d[a] -= l * std::round(d[a] / l);
      }
    }
    return d;
  }

  /// A position brought back into the primary cell on periodic axes.
  Vec3 wrap(Vec3 x) const {
    for (int a = 0; a < 3; ++a) {
      if (periodic[static_cast<std::size_t>(a)]) {
        const double l = upper[a] - lower[a];
        x[a] -= l * std::floor((x[a] - lower[a]) / l);
      }
    }
    return x;
  }
};

}  // namespace beadpack
