// Copyright (c) 2026 the beadpack authors
// SPDX-License-Identifier: MIT
#pragma once

// The wall pass of a dem step: the contacts of one particle with the vessel's walls
// (Walls.hpp), by the laws of the pair contacts with the wall as a body of the beads' own
// material, infinitely heavy and flat (R* = r, m* = m). Called per particle just before its
// leap-frog step, so that a particle's data is read once per step.

#include <cstddef>

#include "core/Vec3.hpp"
#include "packers/dem/ContactLaws.hpp"
#include "packers/dem/StepScratch.hpp"

namespace beadpack::dem {

/// A particle as the wall pass and the integrator see it at the start of its step.
struct Body {
  Vec3 x;    ///< m
  Vec3 v;    ///< m/s (half step)
  Vec3 w;    ///< rad/s (half step)
  double r;  ///< m
};

template <class Normal, bool Tangential, bool Rolling, class Walls>
struct WallForces {
  Normal normal;
  TangentialSpring tangential;  ///< with the wall friction
  RollingModelA rolling;
  Walls walls;
  double dt;                  ///< s
  const double* inv_mass;     ///< per particle, 1/kg
  const double* inv_inertia;  ///< per particle, 1/(kg m²)
  Vec3* wall_shear;           ///< Walls::count springs per particle (particle-major), m

  /// Adds the wall contacts of particle i to its load, and drops the springs of the walls it
  /// no longer touches.
  BEADPACK_HOT_INLINE void add(std::size_t i, const Body& b, Load& load) const {
    constexpr int slots = Walls::count;
    const double ri = b.r;
    const Vec3& vi = b.v;
    const Vec3& wi = b.w;
    Vec3& f = load.force;
    Vec3& cross_sum = load.cross;
    Vec3& torque = load.torque;
    unsigned touched = 0;
    walls.for_each_contact(
        b.x, ri, [&](int slot, const Vec3& nrm, double overlap) BEADPACK_HOT_LAMBDA {
          touched |= 1u << slot;
          const Vec3 v_c = vi + (ri * wi).cross(nrm);
          const double rate = v_c.dot(nrm);
          const NormalResult nr = evaluate_contact(normal, {overlap, rate, 1.0 / inv_mass[i], ri});
          f -= nr.force * nrm;
          if constexpr (Tangential) {
            const Vec3 v_t = v_c - rate * nrm;
            Vec3& sh = wall_shear[i * slots + static_cast<std::size_t>(slot)];
            const Vec3 ft = tangential.evaluate(sh, nrm, v_t, nr, dt);
            f += ft;
            cross_sum += nrm.cross(ft);
          }
          if constexpr (Rolling)
            torque += rolling.evaluate(nrm, wi, ri, nr.force, inv_inertia[i], dt);
        });
    if constexpr (Tangential) {
      // A wall spring whose contact has ended is gone. Most beads touch no wall and their
      // springs are zero already: writing only the loaded ones keeps those lines clean
      // (the array is 1.9 MB for 40,000 beads, written back every step otherwise).
      for (int slot = 0; slot < slots; ++slot) {
        Vec3& sh = wall_shear[i * slots + static_cast<std::size_t>(slot)];
        if (!((touched >> slot) & 1u) && (sh.x() != 0.0 || sh.y() != 0.0 || sh.z() != 0.0))
          sh.setZero();
      }
    } else {
      (void)touched;
    }
  }
};

}  // namespace beadpack::dem
