// Copyright (c) 2026 the beadpack authors
// SPDX-License-Identifier: MIT
#include <catch2/catch.hpp>
#include <cmath>
#include <numbers>

#include "analysis/Fractions.hpp"
#include "analysis/Profiles.hpp"
#include "core/Errors.hpp"
#include "geometry/SphereVolumes.hpp"
#include "support/Lattices.hpp"
#include "support/Tolerances.hpp"

using namespace beadpack;
using Catch::Matchers::WithinAbs;
using Catch::Matchers::WithinRel;

namespace {
constexpr double pi = std::numbers::pi;
}

TEST_CASE("fill height: mean top of the top layer", "[analysis]") {
  Packing p;
  p.container = Container::cylinder(0.02, 0.1);
  p.species_names = {"L"};
  p.add(Vec3(0, 0, 0.001), 0.001, 0);        // top 0.002: more than a diameter below
  p.add(Vec3(0.004, 0, 0.010), 0.001, 0);    // top 0.011
  p.add(Vec3(-0.004, 0, 0.0095), 0.001, 0);  // top 0.0105
  REQUIRE_THAT(fill_height(p), WithinRel(0.01075, tol::round_off));
  // The global fraction is solid over the cylinder up to that height.
  const auto f = compute_packing_fractions(p, {0.5, 0.5, 0.5});
  REQUIRE_THAT(f.global, WithinRel(p.solid_volume() / (pi * 1e-4 * 0.01075), tol::round_off));
}

TEST_CASE("sensor region: insets in largest diameters, error when nothing is left", "[analysis]") {
  Packing p;
  p.container = Container::cylinder(0.035, 0.1);
  p.species_names = {"L", "S"};
  p.add(Vec3(0, 0, 0.05), 0.00125, 0);
  p.add(Vec3(0.01, 0, 0.02), 0.0004, 1);
  const Region g = sensor_region(p, {1.0, 2.0, 2.0}, 0.05);
  REQUIRE_THAT(g.radius, WithinRel(0.0175 - 0.0025, tol::round_off));
  REQUIRE_THAT(g.lower.z(), WithinRel(0.005, tol::round_off));
  REQUIRE_THAT(g.upper.z(), WithinRel(0.045, tol::round_off));
  REQUIRE_THROWS_AS(sensor_region(p, {8.0, 2.0, 2.0}, 0.05), InputError);
  // One sphere straddling the sensor's side: its exact share.
  const Region small = Region::cylinder(0.01, 0.0, 0.1);
  const double inside = solid_volume_in(p, small);
  REQUIRE_THAT(inside, WithinRel(4.0 / 3.0 * pi * std::pow(0.00125, 3) +
                                     sphere_cylinder_volume(p.x[1], p.r[1], 0.01, 0.0, 0.1),
                                 tol::round_off));
}

TEST_CASE("a bed too shallow for the sensor throws, or is measured without one when kept",
          "[analysis]") {
  // One layer of 2 mm spheres on the floor of a 35 mm cylinder: fill height 2 mm, while the
  // default base and top insets take 2 + 2 diameters = 8 mm.
  Packing p;
  p.container = Container::cylinder(0.035, 0.1);
  p.species_names = {"L"};
  for (int k = -3; k <= 3; ++k) p.add(Vec3(0.0025 * k, 0, 0.001), 0.001, 0);
  const RegionInset inset{1.0, 2.0, 2.0};
  REQUIRE_THROWS_AS(compute_packing_fractions(p, inset), InputError);
  const PackingFractions kept = compute_packing_fractions(p, inset, true);
  CHECK_THAT(kept.shallow_bed, Catch::Matchers::Contains("analysis.sensor_inset"));
  CHECK(std::isnan(kept.sensor));
  CHECK(std::isnan(kept.species_sensor[0]));
  CHECK(kept.sensor_particles == 0);
  // The global figure does not need the sensor: seven spheres over the cylinder to 2 mm.
  CHECK_THAT(kept.global, WithinRel(7.0 * 4.0 / 3.0 * pi * 1e-9 / (pi * 0.0175 * 0.0175 * 0.002),
                                    tol::round_off));
  // A wall inset (9 d = 18 mm) wider than the radius leaves nothing across, whatever the bed:
  // still refused.
  CHECK(sensor_region_across(p, inset));
  CHECK_FALSE(sensor_region_across(p, {9.0, 2.0, 2.0}));
  CHECK_THROWS_AS(compute_packing_fractions(p, {9.0, 2.0, 2.0}, true), InputError);
}

TEST_CASE("planar profile of simple cubic is exact in every plane", "[analysis]") {
  // Periodic SC of diameter d: a plane at height t from a layer's centres cuts one disc of
  // radius √(r² − t²) per cell of area d², so φ(t) = π (r² − t²)/d².
  const double d = 2e-3, r = 1e-3;
  const Packing p =
      test::lattices::periodic_lattice(test::lattices::Lattice::SimpleCubic, {4, 4, 4}, d);
  const Region section = container_region(p.container, p.container.size.z());
  const PlanarProfile prof = planar_profile(p, section, 4 * d, d / 7.0, 0.0, 4 * d);
  REQUIRE(prof.z.size() == 28);
  for (std::size_t k = 0; k < prof.z.size(); ++k) {
    const double layer = 0.25 * d + std::round((prof.z[k] - 0.25 * d) / d) * d;
    const double t = prof.z[k] - layer;
    REQUIRE_THAT(prof.phi[k], WithinAbs(pi * (r * r - t * t) / (d * d), tol::geometry));
  }
  // Its mean over a whole period is the mean of π(r² − t²)/d² at those heights (π/6 in the
  // limit of fine planes).
  REQUIRE_THAT(prof.mean, WithinRel(pi / 6.0, 0.01));
}

TEST_CASE("planar and radial profiles in a cylinder", "[analysis]") {
  // One sphere centred on the wall of a cylinder: the plane through its centre sees the
  // circle ∩ disc area exactly.
  Packing p;
  p.container = Container::cylinder(0.02, 0.1);
  p.species_names = {"L"};
  const double r = 1e-3;
  p.add(Vec3(0.01 - 0.5 * r, 0, 0.0105), r, 0);
  const Region section = container_region(p.container, 0.1);
  const PlanarProfile prof = planar_profile(p, section, 0.021, 0.001, 0.0, 0.021);
  REQUIRE_THAT(prof.z[10], WithinRel(0.0105, tol::round_off));
  REQUIRE_THAT(prof.phi[10],
               WithinRel(disc_disc_area(r, 0.01, 0.01 - 0.5 * r) / (pi * 1e-4), tol::round_off));
  // Radial shells: their solid, summed, is the mean solid area of the planes used.
  const RadialProfile rad = radial_profile(p, 0.01, 0.5e-3, 0.0, 0.021, 0.5e-3);
  double solid = 0.0;
  for (std::size_t b = 0; b < rad.rho.size(); ++b) {
    const double lo = b * 0.5e-3, hi = std::min(0.01, (b + 1) * 0.5e-3);
    solid += rad.phi[b] * pi * (hi * hi - lo * lo);
  }
  const PlanarProfile same = planar_profile(p, section, 0.021, 0.5e-3, 0.0, 0.021);
  double planes = 0.0;
  for (double phi : same.phi) planes += phi * pi * 1e-4;
  REQUIRE_THAT(solid, WithinRel(planes / static_cast<double>(same.phi.size()), tol::geometry));
  // Nothing inside the first shells: the sphere sits at the wall.
  REQUIRE(rad.phi[0] == 0.0);
}
