// Copyright (c) 2026 the beadpack authors
// SPDX-License-Identifier: MIT
//
// Layered insertion (see Insertion.hpp); random sequential addition after Widom 1966
// (doi:10.1063/1.1727245).
#include "packers/dem/Insertion.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "core/Errors.hpp"
#include "core/Rng.hpp"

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
  const Container& c = m_scene.container;
  const DemSettings& d = m_scene.dem;
  std::size_t placed = 0;
  while (state.next < m_population.size()) {
    const double radius = 0.5 * m_population.diameter[state.next];
    const std::uint16_t species = m_population.species[state.next];
    bool ok = false;
    Vec3 x = Vec3::Zero();
    for (int attempt = 0; attempt < max_failures && !ok; ++attempt) {
      if (c.is_cylinder()) {
        // Uniform over the disc the centre may occupy without touching the side wall.
        const double rho = (c.radius() - radius) * std::sqrt(pos.uniform());
        const double phi = 2.0 * std::numbers::pi * pos.uniform();
        x.x() = rho * std::cos(phi);
        x.y() = rho * std::sin(phi);
      } else {
        for (int a = 0; a < 2; ++a) {
          x[a] = c.periodic[static_cast<std::size_t>(a)] ? pos.uniform(0.0, c.size[a])
                                                         : pos.uniform(radius, c.size[a] - radius);
        }
      }
      x.z() = pos.uniform(m_slab_lo + radius, m_slab_hi - radius);
      ok = true;
      m_grid.for_each_candidate(x, radius, 0.0, [&](std::uint32_t k) {
        if (!ok) return;
        const double reach = radius + m_r[k];
        if (m_domain.minimum_image(m_x[k] - x).squaredNorm() < reach * reach) ok = false;
      });
    }
    if (!ok) break;  // the slab is full for this bead: it waits for the next layer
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
