// Copyright (c) 2026 the beadpack authors
// SPDX-License-Identifier: MIT
#pragma once

#include "core/Packing.hpp"
#include "scene/Scene.hpp"

namespace beadpack {

/// The deposition packer's own packing fraction: solid volume inside the sensor region over
/// the region's volume. The region is the vessel inset by `inset.wall` largest diameters from
/// the side walls (periodic sides are not walls), `inset.base` from the base and `inset.top`
/// below the bed top, the bed top being the mean over columns (two largest diameters wide) of
/// the highest sphere top in each. Each sphere's volume inside the region is exact
/// (geometry/SphereVolumes).
struct SensorFraction {
  double phi = 0.0;      ///< packing fraction in the sensor region
  double z_lo = 0.0;     ///< region bottom, m
  double z_hi = 0.0;     ///< region top, m
  double bed_top = 0.0;  ///< mean column top, m
  bool global = false;   ///< the bed was too thin for a sensor: solid over vessel volume to bed_top
};

SensorFraction sensor_fraction(const Packing& packing, const AnalysisSettings::SensorInset& inset);

}  // namespace beadpack
