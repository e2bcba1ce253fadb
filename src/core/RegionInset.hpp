// Copyright (c) 2026 the beadpack authors
// SPDX-License-Identifier: MIT
#pragma once

namespace beadpack {

/// How far the sensor region lies in from the wall, the base and the fill height, in
/// largest-bead diameters: the scene key analysis.sensor_inset, as geometry/PackingFractions
/// measures it (one struct for both, so a new side is added once).
struct RegionInset {
  double wall = 1.0;
  double base = 2.0;
  double top = 2.0;
  bool operator==(const RegionInset&) const = default;
};

}  // namespace beadpack
