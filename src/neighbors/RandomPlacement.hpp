// Copyright (c) 2026 the beadpack authors
// SPDX-License-Identifier: MIT
#pragma once

// Random centres in a vessel and random sequential addition (Widom 1966,
// doi:10.1063/1.1727245): the random starts of deposition, of the DEM's insertion layers
// and of the LS compression, one definition each.

#include <optional>
#include <vector>

#include "core/Container.hpp"
#include "core/Rng.hpp"
#include "core/Vec3.hpp"
#include "neighbors/CellGrid.hpp"
#include "neighbors/Domain.hpp"

namespace beadpack {

/// Where random centres are drawn: a box (its periodic axes whole, its walled axes a radius
/// in from each wall), optionally cut to a cylinder about the z axis.
struct PlacementRegion {
  /// How a centre is drawn in a cylinder's disc. Each packer keeps the one it was written
  /// with, so that its draws (and its packings) stay as they are.
  enum class Disc {
    Rejection,  ///< x, y (and z) uniform in the bounding box; outside the disc: no centre
    Polar,      ///< ρ = (R − r)·√u, φ = 2πu: always inside, two draws
  };
  Domain box;
  std::optional<double> cylinder_radius;  ///< the cylinder's inner radius, in box units
  Disc disc = Disc::Rejection;

  /// The vessel `container` over `box` (its bounds, or a slab of them): a cylinder's disc
  /// when it is one.
  static PlacementRegion of(const Container& container, const Domain& box, Disc disc);
};

/// A uniformly random centre for a sphere of radius `radius` in `region`, drawing x, y and,
/// with `axes` = 3, z from `rng` in that order (with Disc::Polar, ρ and φ in place of x and
/// y). Empty when a Disc::Rejection draw fell outside the disc: the caller draws again (or
/// counts it as a failed attempt).
std::optional<Vec3> random_centre(const PlacementRegion& region, double radius, Rng& rng,
                                  int axes = 3);

/// Random sequential addition of one sphere of radius `radius`: up to `attempts` centres
/// from random_centre (a rejected draw is an attempt), the first that overlaps none of the
/// spheres in `grid` (centres `x` and radii `r` by grid index, distances through the grid's
/// minimum image); empty when every attempt failed. The caller inserts the sphere.
std::optional<Vec3> random_clear_centre(const PlacementRegion& region, double radius, int attempts,
                                        Rng& rng, const CellGrid& grid, const std::vector<Vec3>& x,
                                        const std::vector<double>& r);

}  // namespace beadpack
