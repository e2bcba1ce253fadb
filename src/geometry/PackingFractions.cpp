// Copyright (c) 2026 the beadpack authors
// SPDX-License-Identifier: MIT
// Global and sensor packing fractions: Hassan et al., DEM packing of NaCl porogen beads for
// replicated porous metals (see ../shared/seed), §2 — the fill height from the top layer,
// the sensor away from the walls. Sphere ∩ sensor volumes are exact (geometry/SphereVolumes).
#include "geometry/PackingFractions.hpp"

#include <algorithm>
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

Region sensor_region(const Packing& packing, const RegionInset& inset, double height) {
  const Container& c = packing.container;
  const double d = 2.0 * packing.max_radius();
  Region g;
  if (c.is_cylinder()) {
    g = Region::cylinder(c.radius() - inset.wall * d, inset.base * d, height - inset.top * d);
  } else {
    Vec3 lo = Vec3::Zero();
    Vec3 hi = c.size;
    for (int a = 0; a < 2; ++a) {
      if (c.periodic[static_cast<std::size_t>(a)]) continue;
      lo[a] = inset.wall * d;
      hi[a] = c.size[a] - inset.wall * d;
    }
    if (!c.periodic[2]) {
      lo.z() = inset.base * d;
      hi.z() = height - inset.top * d;
    }
    g = Region::box(lo, hi, c.periodic);
  }
  if (g.empty()) {
    throw InputError("analysis.sensor_inset = { wall = " + format_value(inset.wall) +
                     ", base = " + format_value(inset.base) + ", top = " + format_value(inset.top) +
                     " } (largest-bead diameters of " + format_value(d) +
                     " m) leaves no sensor region in a container of lateral extent " +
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

PackingFractions compute_packing_fractions(const Packing& packing, const RegionInset& inset) {
  PackingFractions f;
  f.fill_height = fill_height(packing);
  const Container& c = packing.container;
  const double vessel = c.cross_section() * f.fill_height;
  f.global = vessel > 0.0 ? packing.solid_volume() / vessel : 0.0;
  f.sensor_region = sensor_region(packing, inset, f.fill_height);
  f.sensor = solid_volume_in(packing, f.sensor_region) / f.sensor_region.volume();
  for (const Vec3& x : packing.x) f.sensor_particles += f.sensor_region.contains(x) ? 1 : 0;
  return f;
}

}  // namespace beadpack
