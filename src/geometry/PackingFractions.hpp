// Copyright (c) 2026 the beadpack authors
// SPDX-License-Identifier: MIT
#pragma once

// Packing fractions as the paper measures them. Shared by the analysis and by every packer's
// own figure, so that the two are one definition (Hassan et al., DEM packing of porogen beads,
// §2: global fraction from the height of the top layer, and a smaller "sensor" region away
// from the walls).

#include <cstddef>
#include <string>
#include <vector>

#include "core/Packing.hpp"
#include "core/RegionInset.hpp"
#include "geometry/Region.hpp"

namespace beadpack {

/// The bed height: the mean top (z + r) of the top layer, the spheres whose top lies less
/// than one largest diameter below the highest top, m (strictly less, so that the layer
/// below a crystal's top layer does not count). A box periodic along z has no free surface:
/// its height is lz. 0 for an empty packing.
double fill_height(const Packing& packing);

/// The sensor region: inset from the wall by `inset.wall`, from the base by `inset.base` and
/// from the fill height by `inset.top`, in largest-bead diameters or metres (`inset.unit`).
/// Periodic box axes are not inset (the whole period is measured), so a fully periodic box's
/// sensor is the whole box. Throws InputError when the insets leave nothing.
Region sensor_region(const Packing& packing, const RegionInset& inset, double fill_height);

/// Whether the insets leave a sensor region across the container (the wall inset alone):
/// when they do and sensor_region still throws, the bed is too shallow for the base and top
/// insets.
bool sensor_region_across(const Packing& packing, const RegionInset& inset);

/// Exact solid volume of the packing inside `region`, m³ (closed-form sphere ∩ region volumes).
double solid_volume_in(const Packing& packing, const Region& region);

/// The two packing fractions and what they were measured on.
struct PackingFractions {
  double global = 0.0;       ///< solid volume over the vessel volume up to the fill height
  double sensor = 0.0;       ///< solid volume inside the sensor over the sensor volume
  double fill_height = 0.0;  ///< m
  Region sensor_region;
  std::size_t sensor_particles = 0;  ///< centres inside the sensor
  /// Per species (index as Packing::species), each on the same volume as `global` and
  /// `sensor`: they sum to those to round-off (Hassan et al., §4: φ_L and φ_S of a binary bed).
  std::vector<double> species_global;
  std::vector<double> species_sensor;
  /// The inset the sensor was cut with, in both units (largest diameter = 2 max r).
  RegionInset inset_metres;
  RegionInset inset_diameters;
  /// Not empty when the bed is too shallow for the base and top insets (and
  /// `keep_shallow_bed` was given): why there is no sensor. `sensor` and `species_sensor` are
  /// then NaN, `sensor_particles` 0 and `sensor_region` the empty band the insets leave.
  std::string shallow_bed;
};

/// The fractions of `packing`. A bed too shallow for the sensor's base and top insets throws
/// InputError (sensor_region), or with `keep_shallow_bed` is measured without a sensor.
PackingFractions compute_packing_fractions(const Packing& packing, const RegionInset& inset,
                                           bool keep_shallow_bed = false);

}  // namespace beadpack
