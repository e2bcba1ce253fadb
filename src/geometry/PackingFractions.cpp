// Copyright (c) 2026 the beadpack authors
// SPDX-License-Identifier: MIT
// Global and sensor packing fractions: Hassan et al., DEM packing of NaCl porogen beads for
// replicated porous metals (see ../shared/seed), §2 — the fill height from the top layer,
// the sensor away from the walls. Sphere ∩ sensor volumes are exact (geometry/SphereVolumes).
#include "geometry/PackingFractions.hpp"

#include <algorithm>
#include <cstdint>
#include <limits>
#include <numbers>

#include "core/Errors.hpp"

namespace beadpack {

double fill_height(const Packing& packing) {
  const Container& c = packing.container;
  if (!c.is_cylinder() && c.periodic[2]) return c.size.z();
  if (packing.size() == 0) return 0.0;
  const double d_max = 2.0 * packing.max_radius();
  double highest = -std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < packing.size(); ++i)
    highest = std::max(highest, packing.x[i].z() + packing.r[i]);
  double sum = 0.0;
  std::size_t count = 0;
  for (std::size_t i = 0; i < packing.size(); ++i) {
    const double top = packing.x[i].z() + packing.r[i];
    if (top > highest - d_max) {
      sum += top;
      ++count;
    }
  }
  return sum / static_cast<double>(count);
}

namespace {

// The region the insets cut, empty or not.
Region inset_region(const Packing& packing, const RegionInset& inset, double height) {
  const Container& c = packing.container;
  const double d = 2.0 * packing.max_radius();
  // An inset in metres is multiplied by exactly 1: one formula for both units.
  const double unit = inset.unit == RegionInset::Unit::Metres ? 1.0 : d;
  Region g;
  if (c.is_cylinder()) {
    g = Region::cylinder(c.radius() - inset.wall * unit, inset.base * unit,
                         height - inset.top * unit);
  } else {
    Vec3 lo = Vec3::Zero();
    Vec3 hi = c.size;
    for (int a = 0; a < 2; ++a) {
      if (c.periodic[static_cast<std::size_t>(a)]) continue;
      lo[a] = inset.wall * unit;
      hi[a] = c.size[a] - inset.wall * unit;
    }
    if (!c.periodic[2]) {
      lo.z() = inset.base * unit;
      hi.z() = height - inset.top * unit;
    }
    g = Region::box(lo, hi, c.periodic);
  }
  return g;
}

}  // namespace

bool sensor_region_across(const Packing& packing, const RegionInset& inset) {
  // Without base and top insets any positive height gives the same cut across.
  RegionInset lateral = inset;
  lateral.base = 0.0;
  lateral.top = 0.0;
  return !inset_region(packing, lateral, 1.0).empty();
}

Region sensor_region(const Packing& packing, const RegionInset& inset, double height) {
  const Container& c = packing.container;
  const double d = 2.0 * packing.max_radius();
  const Region g = inset_region(packing, inset, height);
  if (g.empty()) {
    throw InputError("analysis.sensor_inset = { wall = " + format_value(inset.wall) +
                     ", base = " + format_value(inset.base) + ", top = " + format_value(inset.top) +
                     (inset.unit == RegionInset::Unit::Metres
                          ? ", unit = \"m\" }"
                          : " } (largest-bead diameters of " + format_value(d) + " m)") +
                     " leaves no sensor region in a container of lateral extent " +
                     format_value(c.lateral_extent()) + " m filled to " + format_value(height) +
                     " m; use smaller insets");
  }
  return g;
}

double solid_volume_in(const Packing& packing, const Region& region) {
  double v = 0.0;
  for (std::size_t i = 0; i < packing.size(); ++i)
    v += region.sphere_volume(packing.x[i], packing.r[i]);
  return v;
}

PackingFractions compute_packing_fractions(const Packing& packing, const RegionInset& inset,
                                           bool keep_shallow_bed) {
  PackingFractions f;
  f.fill_height = fill_height(packing);
  const Container& c = packing.container;
  const double vessel = c.cross_section() * f.fill_height;
  f.global = vessel > 0.0 ? packing.solid_volume() / vessel : 0.0;
  try {
    f.sensor_region = sensor_region(packing, inset, f.fill_height);
  } catch (const InputError& e) {
    if (!keep_shallow_bed || !sensor_region_across(packing, inset)) throw;
    f.shallow_bed = e.what();
    f.sensor_region = inset_region(packing, inset, f.fill_height);
  }
  // One pass for the total and the species: the total adds the same terms in the same order
  // as solid_volume_in, so it keeps its bits.
  std::size_t species = packing.species_names.size();
  for (const std::uint16_t s : packing.species) species = std::max<std::size_t>(species, s + 1u);
  std::vector<double> cubes(species, 0.0);
  std::vector<double> in_sensor(species, 0.0);
  double sensor_solid = 0.0;
  const bool sensor = f.shallow_bed.empty();
  for (std::size_t i = 0; i < packing.size(); ++i) {
    const double v = sensor ? f.sensor_region.sphere_volume(packing.x[i], packing.r[i]) : 0.0;
    sensor_solid += v;
    in_sensor[packing.species[i]] += v;
    cubes[packing.species[i]] += packing.r[i] * packing.r[i] * packing.r[i];
  }
  // No sensor: its figures are NaN (null in report.json), not the 0 of an empty region.
  const double sensor_volume =
      sensor ? f.sensor_region.volume() : std::numeric_limits<double>::quiet_NaN();
  f.sensor = sensor_solid / sensor_volume;
  for (std::size_t s = 0; s < species; ++s) {
    f.species_global.push_back(vessel > 0.0 ? 4.0 / 3.0 * std::numbers::pi * cubes[s] / vessel
                                            : 0.0);
    f.species_sensor.push_back(in_sensor[s] / sensor_volume);
  }
  if (sensor)
    for (const Vec3& x : packing.x) f.sensor_particles += f.sensor_region.contains(x) ? 1 : 0;
  const double d = 2.0 * packing.max_radius();
  f.inset_metres = inset.in(RegionInset::Unit::Metres, d);
  f.inset_diameters = inset.in(RegionInset::Unit::Diameters, d);
  return f;
}

}  // namespace beadpack
