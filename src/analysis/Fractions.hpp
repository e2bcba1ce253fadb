// Copyright (c) 2026 the beadpack authors
// SPDX-License-Identifier: MIT
#pragma once

// The packing fractions of the analysis: the one definition lives in geometry/PackingFractions
// (the packers report their own figure with it); this adds the scene's settings.

#include "geometry/PackingFractions.hpp"
#include "scene/Scene.hpp"

namespace beadpack {

/// The scene's analysis.sensor_inset as the geometry takes it.
inline RegionInset region_inset(const AnalysisSettings::SensorInset& inset) {
  return {inset.wall, inset.base, inset.top};
}

}  // namespace beadpack
