// Copyright (c) 2026 the beadpack authors
// SPDX-License-Identifier: MIT
#pragma once

// The parking number: how many small spheres can be placed at random on a large one before
// no room is left (random sequential adsorption on the sphere; Hassan et al. §4.2 quote 35 for
// a size ratio of 3), and the geometric upper bound of Fejes Tóth (L. Fejes Tóth, Lagerungen
// in der Ebene, auf der Kugel und im Raum, Springer 1953; the bound on the least distance of
// N points on a sphere).

#include <cstdint>

#include "analysis/Contacts.hpp"
#include "core/Packing.hpp"

namespace beadpack {

/// Fejes Tóth: N ≥ 3 points on a sphere with pairwise angular distances ≥ θ exist only if
/// θ ≤ arccos((cot² ω_N − 1)/2), ω_N = N π / (6 (N − 2)). Returns the largest such N for
/// `min_angle` θ (radians); 2 when θ ≥ 2π/3.
int fejes_toth_bound(double min_angle);

/// The bound for equal small spheres touching a large one at size ratio q = d_L / d_S: the
/// centres sit on a sphere of radius R + r and are ≥ 2r apart, θ = 2 asin(1/(1 + q)).
int parking_upper_bound(double size_ratio);

struct ParkingNumber {
  double mean = 0.0;  ///< small spheres per large one at saturation
  double sd = 0.0;    ///< over trials (sample sd)
  int trials = 0;
};

/// Random sequential adsorption of small spheres on a large one at `size_ratio` d_L / d_S, run
/// to saturation (proved: no point of the sphere is left where another fits) `trials` times
/// with independent streams of `seed`.
ParkingNumber random_parking_number(double size_ratio, int trials, std::uint64_t seed);

/// The parking figures of a packing: its size ratio (mean diameters of the large and small
/// species), the random parking number and the bound at that ratio, and for each large
/// particle its small neighbors (contacts at the analysis gap) against the bound that holds
/// for the radii and centre distances it actually has.
struct Parking {
  std::size_t large = 0;  ///< species index
  std::size_t small = 0;
  double size_ratio = 1.0;
  ParkingNumber parking;
  int upper_bound = 0;
  std::size_t max_count = 0;   ///< most small neighbors of one large particle
  std::size_t violations = 0;  ///< large particles with more than their bound (0 if physical)
  std::size_t checked = 0;     ///< large particles checked
};

Parking compute_parking(const Packing& packing, const Contacts& contacts, int trials,
                        std::uint64_t seed);

}  // namespace beadpack
