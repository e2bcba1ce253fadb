// Copyright (c) 2026 the beadpack authors
// SPDX-License-Identifier: MIT
// Window types and radii: Hassan et al. (see ../shared/seed), §4.2 (types), §4.3 and Fig. 14
// (the radius model, in geometry/Window.cpp).
#include "analysis/Windows.hpp"

#include <algorithm>
#include <limits>

#include "geometry/Window.hpp"

namespace beadpack {

namespace {
struct Accumulator {
  std::size_t count = 0;
  double sum = 0.0;
  double lo = std::numeric_limits<double>::infinity();
  double hi = -std::numeric_limits<double>::infinity();
  void add(double w) {
    ++count;
    sum += w;
    lo = std::min(lo, w);
    hi = std::max(hi, w);
  }
  WindowStats stats(std::size_t of_total) const {
    WindowStats s;
    s.count = count;
    const double nan = std::numeric_limits<double>::quiet_NaN();
    s.fraction = of_total > 0 ? static_cast<double>(count) / static_cast<double>(of_total) : nan;
    s.radius_mean = count ? sum / static_cast<double>(count) : nan;
    s.radius_min = count ? lo : nan;
    s.radius_max = count ? hi : nan;
    return s;
  }
};
}  // namespace

Windows compute_windows(const Packing& packing, const Contacts& contacts, const Region& sensor,
                        double rc) {
  const std::size_t ns = std::max<std::size_t>(1, packing.species_names.size());
  std::vector<char> inside(packing.size());
  for (std::size_t i = 0; i < packing.size(); ++i)
    inside[i] = sensor.contains(packing.x[i]) ? 1 : 0;
  Accumulator all;
  std::vector<Accumulator> pair(ns * ns);
  std::vector<std::size_t> per_species(ns, 0);
  for (std::size_t k = 0; k < contacts.size(); ++k) {
    const std::size_t a = contacts.i[k];
    const std::size_t b = contacts.j[k];
    if (!inside[a] && !inside[b]) continue;
    const double w = window_radius(packing.r[a], packing.r[b], contacts.distance[k], rc);
    all.add(w);
    const std::size_t sa = packing.species[a];
    const std::size_t sb = packing.species[b];
    if (inside[a]) {
      pair[sa * ns + sb].add(w);
      ++per_species[sa];
    }
    if (inside[b]) {
      pair[sb * ns + sa].add(w);
      ++per_species[sb];
    }
  }
  Windows out;
  out.capillary_radius = rc;
  out.species = ns;
  out.all = all.stats(all.count);
  for (std::size_t a = 0; a < ns; ++a)
    for (std::size_t b = 0; b < ns; ++b) out.pair.push_back(pair[a * ns + b].stats(per_species[a]));
  return out;
}

}  // namespace beadpack
