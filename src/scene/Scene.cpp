// Copyright (c) 2026 the beadpack authors
// SPDX-License-Identifier: MIT
#include "scene/Scene.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace beadpack {

double AnalysisSettings::capillary_radius() const {
  const double theta = capillary.contact_angle * std::numbers::pi / 180.0;
  return 2.0 * capillary.surface_tension * std::abs(std::cos(theta)) / capillary.pressure;
}

double AnalysisSettings::contact_gap() const { return gap ? *gap : 2.0 * capillary_radius(); }

std::optional<std::size_t> Scene::species_index(const std::string& n) const {
  for (std::size_t i = 0; i < species.size(); ++i) {
    if (species[i].name == n) return i;
  }
  return std::nullopt;
}

double Scene::largest_diameter() const {
  double d = 0.0;
  for (const auto& s : species) d = std::max(d, s.diameter.largest());
  return d;
}

double Scene::smallest_diameter() const {
  double d = species.empty() ? 0.0 : species.front().diameter.smallest();
  for (const auto& s : species) d = std::min(d, s.diameter.smallest());
  return d;
}

}  // namespace beadpack
