// Copyright (c) 2026 the beadpack authors
// SPDX-License-Identifier: MIT
#pragma once

// What one dem step writes and reads again within the step: not state (DemState holds all of
// that), so a copy of the solver's state resumes a run without it. Grown at list builds, never
// per step.

#include <cstddef>
#include <cstdint>
#include <vector>

#include "core/Vec3.hpp"
#include "neighbors/NeighborList.hpp"
#include "packers/dem/ContactLaws.hpp"

namespace beadpack::dem {

/// What one pair contact puts on its first particle i (the second gets the force and the
/// torque negated, the cross product as it is). Together, so that a particle's gather
/// touches one place per entry.
struct PairOut {
  Vec3 force = Vec3::Zero();  ///< on i, N
  Vec3 cross = Vec3::Zero();  ///< n × F_t, N
  Vec3 roll = Vec3::Zero();   ///< rolling torque on i, N m
};

/// A list entry found in contact this step: the separation j − i, its square, the entry, i, j.
struct Candidate {
  Vec3 d;
  double dist2;
  std::uint32_t p;
  std::uint32_t i;
  std::uint32_t j;
};

/// One particle's load of the step: the sum of its contact forces (N), Σ n × F_t (N) and its
/// rolling torque (N m).
struct Load {
  Vec3 force;
  Vec3 cross;
  Vec3 torque;
};

/// The per-particle load arrays the pair pass adds to and the step takes back (zeroing them
/// for the next step).
struct LoadArrays {
  Vec3* force;
  Vec3* cross;
  Vec3* torque;

  /// Particle i's load, its slots left at zero.
  BEADPACK_HOT_INLINE Load take(std::size_t i) const {
    Load load{force[i], cross[i], torque[i]};
    force[i].setZero();
    cross[i].setZero();
    torque[i].setZero();
    return load;
  }
};

/// The solver's scratch.
struct StepScratch {
  std::vector<PairOut> pair_out;              ///< threaded steps only: one slot per list entry
  std::vector<PairConstants> pair_constants;  ///< per list entry, from the two bodies
  std::vector<Candidate> candidates;          ///< per thread, room for a batch of the longest rows
  std::vector<PairOut> batch_out;  ///< one-thread steps: the forces of a batch's contacts
  std::size_t longest_row = 0;
  // Per particle, the load of the step (zero between steps).
  std::vector<Vec3> force_sum;
  std::vector<Vec3> cross_sum;
  std::vector<Vec3> torque_sum;
  std::vector<std::uint8_t> pair_touching;  ///< per list entry: in contact at the last step
  /// The reverse index: per particle, the entries where it is the second of the pair.
  std::vector<std::uint32_t> rev_offsets;
  std::vector<std::uint32_t> rev_entries;
  /// The previous list and springs, for the history hand-over at a rebuild.
  NeighborList old_list;
  std::vector<Vec3> old_shear;

  LoadArrays loads() { return {force_sum.data(), cross_sum.data(), torque_sum.data()}; }
};

}  // namespace beadpack::dem
