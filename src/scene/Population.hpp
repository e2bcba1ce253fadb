// Copyright (c) 2026 the beadpack authors
// SPDX-License-Identifier: MIT
#pragma once

#include <cstdint>
#include <vector>

#include "scene/Scene.hpp"

namespace beadpack {

/// The beads a run pours, in pouring order: species index and diameter (m) of each. dem and
/// deposition draw the same population for the same scene and seed.
struct Population {
  std::vector<std::uint16_t> species;
  std::vector<double> diameter;
  std::size_t size() const { return species.size(); }
};

/// How many beads the scene asks for: its count, or the count whose solid volume fills the
/// vessel to `fill_height` at packing fraction `phi_guess`.
std::size_t planned_count(const Scene& scene, double phi_guess = 0.6);

/// Counts per species by the scene's volume fractions (largest remainder, so they add up to
/// `count` exactly), sizes from each species' distribution (stream Sizes), order shuffled
/// (stream Species). Depends on nothing but scene, seed and count.
Population draw_population(const Scene& scene, std::uint64_t seed, std::size_t count);

}  // namespace beadpack
