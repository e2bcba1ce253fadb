// Copyright (c) 2026 the beadpack authors
// SPDX-License-Identifier: MIT
#pragma once

#include "core/Rng.hpp"

namespace beadpack {

/// A distribution of bead diameters, metres. Normal is truncated to [min, max] (sieved beads).
struct SizeDistribution {
  enum class Kind { Fixed, Uniform, Normal };

  Kind kind = Kind::Fixed;
  double value = 0.0;  ///< Fixed: the diameter, m
  double mean = 0.0;   ///< Normal: mean before truncation, m
  double sd = 0.0;     ///< Normal: sd before truncation, m
  double min = 0.0;    ///< Uniform and Normal: smallest diameter, m
  double max = 0.0;    ///< Uniform and Normal: largest diameter, m

  static SizeDistribution fixed(double diameter);
  static SizeDistribution uniform(double min, double max);
  static SizeDistribution normal(double mean, double sd, double min, double max);

  /// One diameter, m. Truncated normal by rejection (the accepted band always has
  /// positive probability: validation requires min < max around a finite sd).
  double sample(Rng& rng) const;
  double smallest() const;  ///< m
  double largest() const;   ///< m
  /// Mean diameter of the (truncated) distribution, m.
  double mean_diameter() const;
  /// Mean sphere volume π<d³>/6 of the (truncated) distribution, m³.
  double mean_volume() const;

  bool operator==(const SizeDistribution&) const = default;
};

}  // namespace beadpack
