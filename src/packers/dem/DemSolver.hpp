// Copyright (c) 2026 the beadpack authors
// SPDX-License-Identifier: MIT
#pragma once

// The soft-sphere DEM integrator (Cundall & Strack 1979, doi:10.1680/geot.1979.29.1.47):
// half-step leap-frog for translation and rotation, pair forces from a Verlet list built by
// neighbors/ with a skin and rebuilt when a particle has moved half the skin, walls of the
// container. The force kernel is a template on the normal law, tangential on/off, rolling
// on/off and the wall set, instantiated for every combination and chosen once at
// construction, so a run pays only for the physics its scene turns on.
//
// Threads: OpenMP over particles. On one thread each pair force is added straight to both
// particles; on several it is computed once into its list slot and each particle gathers its
// slots. Both orders of summation are the same, so 1 and 2 threads give bit-identical
// trajectories.
//
// Contacts: each list row is first compacted to the entries in contact, then the contacts of
// a batch of rows are evaluated four (AVX2, where the CPU has it) or two (SSE2) at a time,
// one per vector lane (Lanes.hpp), by the one formula that also evaluates them one at a time
// (each law is a template over the number type, ContactLaws.hpp): every lane does the IEEE
// operations of the one-at-a-time kernel, so the lanes change the speed, never the bits.

#include <cstddef>
#include <cstdint>
#include <optional>
#include <vector>

#include "core/Container.hpp"
#include "neighbors/NeighborList.hpp"
#include "packers/dem/DemModel.hpp"
#include "packers/dem/DemState.hpp"

namespace beadpack::dem {

/// What the solver needs: the laws, the vessel, gravity, the step and the list skin.
struct SolverConfig {
  ContactModel model;
  Container container;
  Vec3 gravity = Vec3(0.0, 0.0, -9.81);  ///< m/s²
  double dt = 1e-6;                      ///< s
  double skin = 1e-4;                    ///< Verlet skin, m
  double r_min = 1e-3;                   ///< smallest radius that will be added, m
  double r_max = 1e-3;                   ///< largest radius, m
  /// Below this many particles a step runs on one thread: it is too short to share (the
  /// fork/join would cost more than it saves, and on a loaded machine a descheduled thread
  /// stalls every barrier). Results do not depend on it.
  std::ptrdiff_t parallel_min_particles = 2000;
  /// Contacts evaluated four at a time (4: AVX2 lanes where the CPU has them, else two), two
  /// at a time (2: SSE2 lanes) or one at a time (1). All give the same forces, bit for bit
  /// (each lane does the scalar code's IEEE operations in its order, no FMA); 1 is the
  /// reference the tests compare against.
  int pair_lanes = 4;
};

/// Figures of the steps since the last `take_step_figures`.
struct StepFigures {
  double max_speed = 0.0;     ///< largest translational speed seen at any step, m/s
  std::int64_t rebuilds = 0;  ///< neighbour-list rebuilds
};

class DemSolver {
 public:
  explicit DemSolver(const SolverConfig& config);

  const SolverConfig& config() const { return m_config; }
  DemState& state() { return m_state; }
  const DemState& state() const { return m_state; }

  /// Reserves room for `n` particles (so that adding them allocates once).
  void reserve(std::size_t n);
  /// Adds a sphere of radius r (m) and density (kg/m³) at x with velocity v and spin w.
  void add(const Vec3& x, const Vec3& v, double r, double density, std::uint16_t species,
           const Vec3& w = Vec3::Zero());
  /// Advances `steps` time steps.
  void advance(std::int64_t steps);
  /// Figures accumulated since the last call, then reset.
  StepFigures take_step_figures();

  /// Σ ½ m v² + ½ I ω² with the stored (half-step) velocities, J.
  double kinetic_energy() const;
  /// Largest and mean pair overlap over the smaller diameter, over pairs in contact.
  std::pair<double, double> overlap_figures() const;
  /// Number of pairs in contact.
  std::size_t contact_count() const;
  /// Tests: rebuild the neighbour list before every step (history must carry across).
  void set_rebuild_every_step(bool on) { m_rebuild_every_step = on; }

 private:
  template <class Normal, bool Tangential, bool Rolling, class Walls, bool Periodic>
  friend struct Kernel;

  void rebuild();

  SolverConfig m_config;
  DemState m_state;
  NeighborBuilder m_builder;
  Domain m_domain;
  bool m_periodic = false;
  bool m_needs_rebuild = true;
  bool m_rebuild_every_step = false;
  void (*m_advance)(DemSolver&, std::int64_t) = nullptr;
  StepFigures m_figures;

  // Scratch (not state): per list entry, the force on i, n × F_t and the rolling torque on i
  // (together, so that a particle's gather touches one place per entry);
  // the reverse index (entries where a particle is the second of the pair); the previous
  // list and springs for the history hand-over.
  struct PairOut {
    Vec3 force = Vec3::Zero();  // on i, N
    Vec3 cross = Vec3::Zero();  // n × F_t, N
    Vec3 roll = Vec3::Zero();   // rolling torque on i, N m
  };
  std::vector<PairOut> m_pair_out;              // threaded steps only: one slot per list entry
  std::vector<PairConstants> m_pair_constants;  // per list entry, from the two bodies
  // A list entry found in contact this step: the separation j − i, its square, the entry, i, j.
  struct Candidate {
    Vec3 d;
    double dist2;
    std::uint32_t p;
    std::uint32_t i;
    std::uint32_t j;
  };
  std::vector<Candidate> m_candidates;  // per thread, room for a batch of the longest rows
  std::vector<PairOut> m_batch_out;     // one-thread steps: the forces of a batch's contacts
  std::size_t m_longest_row = 0;
  // Per particle, the pair force, Σ n × F_t and the rolling torque of the step (zero between
  // steps).
  std::vector<Vec3> m_force_sum;
  std::vector<Vec3> m_cross_sum;
  std::vector<Vec3> m_torque_sum;
  std::vector<std::uint8_t> m_pair_touching;
  std::vector<std::uint32_t> m_rev_offsets;
  std::vector<std::uint32_t> m_rev_entries;
  NeighborList m_old_list;
  std::vector<Vec3> m_old_shear;
};

}  // namespace beadpack::dem
