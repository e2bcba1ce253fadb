// Copyright (c) 2026 the beadpack authors
// SPDX-License-Identifier: MIT
#pragma once

// The state of a Lubachevsky–Stillinger compression as plain data (Lubachevsky & Stillinger
// 1990, J. Stat. Phys. 60:561, doi:10.1007/BF01025983): everything the event loop needs to
// go on exactly, so that a checkpoint is a copy of this struct; the event queue and the
// neighbor lists are rebuilt from it (LsEngine's constructor).
//
// Internal units: lengths in mean nominal bead diameters d̄, masses in bead masses (every
// bead has mass 1: the jammed structure does not depend on masses, and equal masses keep
// the small beads of a mixture from outrunning the large ones), energies in kT (kT = 1), so
// the thermal speed per component is 1 and the time unit is d̄·√(m/kT).

#include <array>
#include <cstdint>
#include <vector>

#include "core/LargeArray.hpp"
#include "core/Rng.hpp"
#include "core/Vec3.hpp"
#include "neighbors/Domain.hpp"

namespace beadpack {

/// One hard sphere, stored at its own local time (Donev et al. 2005's delayed update: a
/// sphere's position is brought forward only when one of its events is processed). One
/// cache line, in this field order: the contact scan (ContactScan.cpp) loads it as two
/// 32-byte halves.
struct alignas(64) LsParticle {
  Vec3 x = Vec3::Zero();  ///< centre at local time `t`, d̄
  double t = 0.0;         ///< local time, from LsState's time base
  Vec3 v = Vec3::Zero();  ///< velocity, √(kT/m)
  double a = 1.0;         ///< diameter factor: the diameter at time t is a·s(t), d̄
};

/// The region a sphere may not leave before its neighbors are looked up again (Donev et
/// al.'s bounding neighborhood): the sphere stays inside this ball, and two spheres can
/// collide only when their balls overlap.
struct LsNeighborhood {
  Vec3 centre = Vec3::Zero();  ///< d̄
  double radius = 0.0;         ///< d̄
};

/// The box or cylinder the spheres live in, internal units. A cylinder has its axis along z
/// through x = y = 0 and walls at z = lower.z and z = upper.z (unless z is periodic); a box
/// has a pair of walls on each non-periodic axis.
struct LsBounds {
  Vec3 lower = Vec3::Zero();
  Vec3 upper = Vec3::Ones();
  std::array<bool, 3> periodic{true, true, true};
  bool cylinder = false;
  double cylinder_radius = 0.0;  ///< d̄

  Vec3 length() const { return upper - lower; }
  /// Volume available to the spheres, d̄³.
  double volume() const;
  /// The bounds as the neighbor search and the periodic images see them (a cylinder's x
  /// and y are walls, never periodic).
  Domain domain() const;
};

/// Everything about a run that an exact resume needs.
struct LsState {
  LsBounds bounds;
  LargeArray<LsParticle> particles;
  LargeArray<LsNeighborhood> neighborhoods;  ///< empty: centred on the spheres at the start

  double time = 0.0;            ///< now, measured from the time base
  double elapsed = 0.0;         ///< simulated time before the time base
  double scale = 1.0;           ///< s at the time base: diameters are a_i·s(t)
  double growth_rate = 0.0;     ///< γ = ds/dt, d̄ per time unit (see packers/ls/Ls.cpp)
  double kinetic_target = 0.0;  ///< kinetic energy each rescaling restores: (3/2)·N·kT
  Rng rng{0};                   ///< the run's velocity stream, for whatever draws come later

  std::int64_t events = 0;      ///< collisions + wall collisions + neighborhood exits
  std::int64_t collisions = 0;  ///< pair collisions
  std::int64_t wall_collisions = 0;
  std::int64_t exits = 0;  ///< neighborhood renewals
  std::int64_t stale = 0;  ///< invalidated events met in the queue (not in `events`)
  std::int64_t rescales = 0;
  std::int64_t grid_rebuilds = 0;  ///< cell grids of the neighborhoods built anew
  double wall_impulse = 0.0;       ///< Σ J over every wall collision so far, √(m kT)

  // The pressure window (collision virial, Allen & Tildesley 1987, §2.4):
  // p = PV/(NkT) = 1 + (Σ σ_ij·Δp_ij + Σ r_i·J_i) / (3 N kT Δt). The second sum runs over the
  // sphere–wall collisions (r_i the sphere's radius, J_i the normal impulse the wall takes):
  // by the virial theorem with the wall forces acting at the contact points, 3PV = 2K +
  // Σ σ Δp/Δt + Σ r J/Δt with P the pressure on the vessel's walls (∮ x·n dA = 3V), so p is
  // the vessel's own PV/(NkT); a periodic box has no wall term.
  double window_start = 0.0;  ///< from the time base
  std::int64_t window_collisions = 0;
  double window_virial = 0.0;   ///< Σ σ_ij·|Δp_ij| over the window
  double window_kinetic = 0.0;  ///< kinetic energy when the window opened
  double pressure = 0.0;        ///< reduced pressure of the last closed window
  double collision_rate = 0.0;  ///< collisions per particle per time unit, last window
  double max_overlap_rel =
      0.0;  ///< largest pair overlap met at a collision, over the smaller diameter
  double max_wall_overlap_rel = 0.0;  ///< the same against a wall, over the diameter

  /// s at time `t` (from the time base).
  double scale_at(double t) const { return scale + growth_rate * t; }
};

}  // namespace beadpack
