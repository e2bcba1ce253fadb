// Copyright (c) 2026 the beadpack authors
// SPDX-License-Identifier: MIT
#include "scene/Population.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>

#include "core/Rng.hpp"

namespace beadpack {

std::size_t planned_count(const Scene& scene, double phi_guess) {
  if (scene.composition.count) return *scene.composition.count;
  // Solid volume needed, shared between species by volume fraction; each species' share
  // divided by its mean bead volume gives its count.
  const double solid = phi_guess * scene.container.volume_below(*scene.composition.fill_height);
  double count = 0.0;
  for (std::size_t s = 0; s < scene.species.size(); ++s) {
    count +=
        solid * scene.composition.volume_fractions[s] / scene.species[s].diameter.mean_volume();
  }
  return std::max<std::size_t>(1, static_cast<std::size_t>(std::llround(count)));
}

Population draw_population(const Scene& scene, std::uint64_t seed, std::size_t count) {
  const std::size_t ns = scene.species.size();
  std::vector<double> weight(ns);
  for (std::size_t s = 0; s < ns; ++s) {
    weight[s] = scene.composition.volume_fractions[s] / scene.species[s].diameter.mean_volume();
  }
  const double total_weight = std::accumulate(weight.begin(), weight.end(), 0.0);
  std::vector<std::size_t> n(ns);
  std::vector<std::pair<double, std::size_t>> remainder;
  std::size_t assigned = 0;
  for (std::size_t s = 0; s < ns; ++s) {
    const double exact = static_cast<double>(count) * weight[s] / total_weight;
    n[s] = static_cast<std::size_t>(std::floor(exact));
    assigned += n[s];
    remainder.emplace_back(exact - std::floor(exact), s);
  }
  std::stable_sort(remainder.begin(), remainder.end(),
                   [](const auto& a, const auto& b) { return a.first > b.first; });
  for (std::size_t k = 0; assigned < count; ++k, ++assigned) ++n[remainder[k % ns].second];

  Population pop;
  pop.species.reserve(count);
  pop.diameter.reserve(count);
  for (std::size_t s = 0; s < ns; ++s) {
    Rng sizes = Rng::stream(seed, Stream::Sizes, s);
    for (std::size_t k = 0; k < n[s]; ++k) {
      pop.species.push_back(static_cast<std::uint16_t>(s));
      pop.diameter.push_back(scene.species[s].diameter.sample(sizes));
    }
  }
  Rng order = Rng::stream(seed, Stream::Species);
  for (std::size_t i = pop.size(); i > 1; --i) {
    const std::size_t j = order.below(i);
    std::swap(pop.species[i - 1], pop.species[j]);
    std::swap(pop.diameter[i - 1], pop.diameter[j]);
  }
  return pop;
}

}  // namespace beadpack
