// Copyright (c) 2026 the beadpack authors
// SPDX-License-Identifier: MIT
#pragma once

// The integrator of a dem step: half-step leap-frog for translation and rotation (Allen &
// Tildesley, Computer Simulation of Liquids (1987) §3.2), one particle at a time from its
// load of the step.

#include <algorithm>
#include <cstddef>

#include "core/Vec3.hpp"
#include "packers/dem/ContactLaws.hpp"
#include "packers/dem/StepScratch.hpp"
#include "packers/dem/WallForces.hpp"

namespace beadpack::dem {

/// `Spin`: the particles turn (some law exerts a torque); without it ω is left alone.
template <bool Spin>
struct LeapFrog {
  Vec3* x;                    ///< m
  Vec3* v;                    ///< m/s, at t − dt/2
  Vec3* w;                    ///< rad/s, at t − dt/2
  const double* r;            ///< m
  const double* inv_mass;     ///< 1/kg
  const double* inv_inertia;  ///< 1/(kg m²)
  const Vec3* x_at_build;     ///< positions at the last list build, m
  Vec3 gravity;               ///< m/s²
  double dt;                  ///< s

  /// Particle i at the start of its step.
  BEADPACK_HOT_INLINE Body body(std::size_t i) const { return {x[i], v[i], w[i], r[i]}; }

  /// Moves particle i (`b` = body(i)) by its load. Raises `vmax2` to its new speed squared and
  /// `disp2` to its squared displacement since the list was built.
  BEADPACK_HOT_INLINE void step(std::size_t i, const Body& b, const Load& load, double& vmax2,
                                double& disp2) const {
    const Vec3 v_new = b.v + (load.force * inv_mass[i] + gravity) * dt;
    const Vec3 x_new = b.x + v_new * dt;
    v[i] = v_new;
    x[i] = x_new;
    if constexpr (Spin) {
      w[i] = b.w + (b.r * load.cross + load.torque) * (inv_inertia[i] * dt);
    }
    vmax2 = std::max(vmax2, v_new.squaredNorm());
    disp2 = std::max(disp2, (x_new - x_at_build[i]).squaredNorm());
  }
};

}  // namespace beadpack::dem
