// Copyright (c) 2026 the beadpack authors
// SPDX-License-Identifier: MIT
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "core/Container.hpp"
#include "core/Vec3.hpp"

namespace beadpack {

/// The shared result of every packer and the input of every analysis: the container and a
/// structure of arrays of spheres. SI metres. `species[i]` indexes `species_names`.
struct Packing {
  Container container;
  std::vector<std::string> species_names;
  std::vector<std::int64_t> id;  ///< as read from a file, or 1..N
  std::vector<Vec3> x;           ///< centres, m
  std::vector<double> r;         ///< radii, m
  std::vector<std::uint16_t> species;

  std::size_t size() const { return x.size(); }
  void reserve(std::size_t n);
  /// Appends a sphere with id = size() + 1.
  void add(const Vec3& centre, double radius, std::uint16_t species_index);
  /// Largest radius, m (0 when empty).
  double max_radius() const;
  double min_radius() const;
  /// Total solid volume, m³.
  double solid_volume() const;

  bool operator==(const Packing&) const = default;
};

}  // namespace beadpack
