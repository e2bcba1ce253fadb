// Copyright (c) 2026 the beadpack authors
// SPDX-License-Identifier: MIT
//
// Layered insertion (see Insertion.hpp); random sequential addition after Widom 1966
// (doi:10.1063/1.1727245).
#include "packers/dem/Insertion.hpp"

#include <optional>

#include "core/Errors.hpp"
#include "core/Rng.hpp"
#include "neighbors/RandomPlacement.hpp"

namespace beadpack::dem {

namespace {

// Two largest diameters thick: deep enough that a layer holds a useful number of beads, thin
// enough that it falls clear in a few milliseconds.
double slab_thickness(const Scene& scene) { return 2.0 * scene.largest_diameter(); }

Domain slab_domain(const Scene& scene) {
  const double top = scene.container.top();
  Domain d = Domain::of(scene.container);
  d.lower.z() = top - slab_thickness(scene);
  d.upper.z() = top;
  d.periodic[2] = false;
  return d;
}

}  // namespace

LayerInserter::LayerInserter(const Scene& scene, std::uint64_t seed, const Population& population)
    : m_scene(scene),
      m_seed(seed),
      m_population(population),
      m_slab_lo(scene.container.top() - slab_thickness(scene)),
      m_slab_hi(scene.container.top()),
      m_domain(slab_domain(scene)),
      m_grid(m_domain, 0.5 * scene.smallest_diameter(), 0.5 * scene.largest_diameter(), 0.0) {
  if (m_slab_lo <= 0.0) {
    throw InputError("container height " + format_value(scene.container.top()) +
                     " m leaves no room for the insertion slab (two largest diameters, " +
                     format_value(slab_thickness(scene)) + " m) above the base");
  }
}

bool LayerInserter::slab_clear(const Particles& particles) const {
  for (std::size_t i = 0; i < particles.size(); ++i) {
    if (particles.x[i].z() + particles.r[i] > m_slab_lo) return false;
  }
  return true;
}

std::size_t LayerInserter::insert_layer(DemSolver& solver, InsertionState& state) {
  const Particles& existing = solver.state().particles;
  m_grid.clear();
  m_x.clear();
  m_r.clear();
  // Beads still reaching into the slab are obstacles for this layer.
  for (std::size_t i = 0; i < existing.size(); ++i) {
    if (existing.x[i].z() + existing.r[i] > m_slab_lo) {
      m_grid.insert(static_cast<std::uint32_t>(m_x.size()), existing.x[i], existing.r[i]);
      m_x.push_back(existing.x[i]);
      m_r.push_back(existing.r[i]);
    }
  }
  Rng pos = Rng::stream(m_seed, Stream::Positions, state.layer);
  Rng vel = Rng::stream(m_seed, Stream::Velocities, state.layer);
  const DemSettings& d = m_scene.dem;
  const PlacementRegion region =
      PlacementRegion::of(m_scene.container, m_domain, PlacementRegion::Disc::Polar);
  std::size_t placed = 0;
  while (state.next < m_population.size()) {
    const double radius = 0.5 * m_population.diameter[state.next];
    const std::uint16_t species = m_population.species[state.next];
    const std::optional<Vec3> found =
        random_clear_centre(region, radius, max_failures, pos, m_grid, m_x, m_r);
    if (!found) break;  // the slab is full for this bead: it waits for the next layer
    const Vec3& x = *found;
    const double s = d.insert_speed_spread;
    const Vec3 v(vel.uniform(-s, s), vel.uniform(-s, s), -d.insert_speed + vel.uniform(-s, s));
    solver.add(x, v, radius, m_scene.species[species].density, species);
    m_grid.insert(static_cast<std::uint32_t>(m_x.size()), x, radius);
    m_x.push_back(x);
    m_r.push_back(radius);
    ++state.next;
    ++placed;
  }
  ++state.layer;
  return placed;
}

}  // namespace beadpack::dem
