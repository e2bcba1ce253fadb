// Copyright (c) 2026 the beadpack authors
// SPDX-License-Identifier: MIT
#pragma once

// The vessel's walls as the DEM sees them: flat rigid walls of the beads' own material, each
// with a slot for its tangential history. The cylinder side is treated as flat at the contact
// (R* = r, as LIGGGHTS' primitive walls do): its curvature (R_c/r ≥ 7 in the paper's
// scenes) would raise R* by under 15 % and change the contact stiffness by under 4 %.

#include <cmath>

#include "core/Vec3.hpp"
#include "packers/dem/ContactLaws.hpp"

namespace beadpack::dem {

/// Flat base at z = 0 and a cylinder side wall of radius `radius` around the z axis.
struct CylinderWalls {
  static constexpr int count = 2;
  double radius = 0.0;  ///< m

  /// Calls visit(slot, n, overlap) for each wall that sphere (x, r) touches; n is the unit
  /// normal from the centre towards the wall.
  template <class Visit>
  BEADPACK_HOT_INLINE void for_each_contact(const Vec3& x, double r, Visit&& visit) const {
    visit_slot(x, r, 0, visit);
    visit_slot(x, r, 1, visit);
  }
  /// Overlap with wall `slot` (≤ 0: clear) and the normal towards it.
  template <class Visit>
  BEADPACK_HOT_INLINE void visit_slot(const Vec3& x, double r, int slot, Visit&& visit) const {
    if (slot == 0) {
      if (x.z() < r) visit(0, Vec3(0.0, 0.0, -1.0), r - x.z());
      return;
    }
    const double rho2 = x.x() * x.x() + x.y() * x.y();
    const double reach = radius - r;
    if (rho2 > reach * reach && rho2 > 0.0) {
      const double rho = std::sqrt(rho2);
      visit(1, Vec3(x.x() / rho, x.y() / rho, 0.0), rho - reach);
    }
  }
};

/// A box [0, lx] × [0, ly] × [0, lz]: six walls, of which the periodic x and y sides are
/// skipped (z is never periodic under gravity). Slots: −x, +x, −y, +y, base, top.
struct BoxWalls {
  static constexpr int count = 6;
  Vec3 size = Vec3::Zero();  ///< m
  bool periodic_x = false;
  bool periodic_y = false;

  template <class Visit>
  BEADPACK_HOT_INLINE void for_each_contact(const Vec3& x, double r, Visit&& visit) const {
    for (int slot = 0; slot < count; ++slot) visit_slot(x, r, slot, visit);
  }
  template <class Visit>
  BEADPACK_HOT_INLINE void visit_slot(const Vec3& x, double r, int slot, Visit&& visit) const {
    const int axis = slot / 2;
    if ((axis == 0 && periodic_x) || (axis == 1 && periodic_y)) return;
    const bool upper = (slot % 2) == 1;
    const double overlap = upper ? x[axis] + r - size[axis] : r - x[axis];
    if (overlap > 0.0) {
      Vec3 n = Vec3::Zero();
      n[axis] = upper ? 1.0 : -1.0;
      visit(slot, n, overlap);
    }
  }
};

}  // namespace beadpack::dem
