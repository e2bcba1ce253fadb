// Copyright (c) 2026 the beadpack authors
// SPDX-License-Identifier: MIT
#include "core/Packing.hpp"

#include <algorithm>
#include <numbers>

namespace beadpack {

void Packing::reserve(std::size_t n) {
  id.reserve(n);
  x.reserve(n);
  r.reserve(n);
  species.reserve(n);
}

void Packing::add(const Vec3& centre, double radius, std::uint16_t species_index) {
  id.push_back(static_cast<std::int64_t>(x.size()) + 1);
  x.push_back(centre);
  r.push_back(radius);
  species.push_back(species_index);
}

double Packing::max_radius() const {
  return r.empty() ? 0.0 : *std::max_element(r.begin(), r.end());
}
double Packing::min_radius() const {
  return r.empty() ? 0.0 : *std::min_element(r.begin(), r.end());
}

double Packing::solid_volume() const {
  double v = 0.0;
  for (double ri : r) v += ri * ri * ri;
  return 4.0 / 3.0 * std::numbers::pi * v;
}

}  // namespace beadpack
