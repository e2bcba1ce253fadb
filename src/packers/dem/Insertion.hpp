// Copyright (c) 2026 the beadpack authors
// SPDX-License-Identifier: MIT
#pragma once

// Layered insertion at the top of the vessel, as the paper's DEM fills its moulds ("particles
// are added gradually in layers, each with a random initial velocity within a narrow range").
// Each layer places, in pouring order, as many beads as fit without overlap at random
// positions in a slab under the top (random sequential addition: a bead that fails
// `max_failures` random positions in a row closes the layer), each moving down at
// dem.insert_speed with a uniform spread of ±dem.insert_speed_spread on every component.
// The next layer comes when every bead is below the slab.

#include <cstdint>
#include <vector>

#include "neighbors/CellGrid.hpp"
#include "packers/dem/DemSolver.hpp"
#include "scene/Population.hpp"
#include "scene/Scene.hpp"

namespace beadpack::dem {

class LayerInserter {
 public:
  /// Random positions a bead tries before its layer is closed.
  static constexpr int max_failures = 200;

  LayerInserter(const Scene& scene, std::uint64_t seed, const Population& population);

  /// Places the next layer into `solver`; returns how many beads it placed.
  std::size_t insert_layer(DemSolver& solver, InsertionState& state);
  bool done(const InsertionState& state) const { return state.next >= m_population.size(); }
  /// Every bead lies wholly below the slab (the previous layer has fallen clear).
  bool slab_clear(const Particles& particles) const;
  double slab_bottom() const { return m_slab_lo; }  ///< m
  double slab_top() const { return m_slab_hi; }     ///< m

 private:
  const Scene& m_scene;
  std::uint64_t m_seed;
  const Population& m_population;
  double m_slab_lo = 0.0;
  double m_slab_hi = 0.0;
  Domain m_domain;
  CellGrid m_grid;
  std::vector<Vec3> m_x;  // scratch: beads in the slab (already there, then placed)
  std::vector<double> m_r;
};

}  // namespace beadpack::dem
