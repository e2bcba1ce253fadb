// Copyright (c) 2026 the beadpack authors
// SPDX-License-Identifier: MIT
// Crystals with exact answers (issue 6): coordination shells and packing fractions of SC,
// BCC and FCC, the SC + body-centre binary, and the network of two separated blocks.
#include <catch2/catch.hpp>
#include <cmath>
#include <numbers>

#include "analysis/Analysis.hpp"
#include "analysis/Contacts.hpp"
#include "analysis/Coordination.hpp"
#include "analysis/Fractions.hpp"
#include "analysis/Network.hpp"
#include "analysis/Windows.hpp"
#include "geometry/Window.hpp"
#include "support/Lattices.hpp"
#include "support/Tolerances.hpp"

using namespace beadpack;
using namespace beadpack::test::lattices;
using Catch::Matchers::WithinAbs;
using Catch::Matchers::WithinRel;

namespace {
constexpr double pi = std::numbers::pi;
constexpr double d = 2.25e-3;  // the paper's large beads, m

// Every particle of the sensor has exactly `cn` contacts.
void require_all(const CountStats& s, double cn) {
  REQUIRE(s.n > 0);
  REQUIRE_THAT(s.mean, WithinAbs(cn, tol::round_off));
  REQUIRE_THAT(s.sd, WithinAbs(0.0, tol::round_off));
  REQUIRE(s.histogram.size() == static_cast<std::size_t>(cn) + 1);
  REQUIRE(s.histogram.back() == s.n);
}

CountStats coordination_at(const Packing& p, double gap, bool exact = false) {
  const auto f = compute_packing_fractions(p, RegionInset{});
  return compute_coordination(p, find_contacts(p, gap), f.sensor_region, exact).all;
}
}  // namespace

TEST_CASE("FCC: CN 12 inside, sensor fraction pi/sqrt(18)", "[analysis][validation]") {
  const double fcc = pi / std::sqrt(18.0);
  SECTION("periodic: the sensor is the whole box") {
    const Packing p = periodic_lattice(Lattice::FaceCentred, {4, 4, 4}, d);
    const auto f = compute_packing_fractions(p, RegionInset{});
    REQUIRE_THAT(f.sensor, WithinRel(fcc, tol::round_off));
    REQUIRE_THAT(f.global, WithinRel(fcc, tol::round_off));
    REQUIRE(f.sensor_particles == p.size());
    require_all(coordination_at(p, 0.0), 12);
    require_all(coordination_at(p, 30e-6), 12);  // the next shell is 0.41 d away
  }
  SECTION("finite block in a closed box") {
    const Packing p = lattice_block(Lattice::FaceCentred, {7, 7, 7}, d);
    // Sensor inset one diameter from the walls: every sensor particle has its full shell.
    require_all(coordination_at(p, 0.0), 12);
    // Any box of whole unit cells inside the block holds exactly 4 spheres' volume per cell,
    // wherever it sits (the integral of a periodic density over whole periods); this one cuts
    // spheres by faces, edges and corners, so it exercises every exact-volume branch.
    const double a = touching_edge(Lattice::FaceCentred, d);
    const Vec3 lo = Vec3(1.37 * a, 1.11 * a, 1.52 * a);
    const Region cells = Region::box(lo, lo + Vec3(3 * a, 2 * a, 3 * a));
    REQUIRE_THAT(solid_volume_in(p, cells) / cells.volume(), WithinRel(fcc, tol::geometry));
    // The settings' sensor does not align with cells: φ only approaches the bulk value.
    const auto f = compute_packing_fractions(p, RegionInset{});
    REQUIRE_THAT(f.sensor, WithinRel(fcc, 0.03));
  }
}

TEST_CASE("BCC: CN 8 at contact, 14 once the gap passes (2/sqrt(3) - 1) d",
          "[analysis][validation]") {
  const Packing p = periodic_lattice(Lattice::BodyCentred, {4, 4, 4}, d);
  const double second = (2.0 / std::sqrt(3.0) - 1.0) * d;
  require_all(coordination_at(p, 0.0), 8);
  require_all(coordination_at(p, 0.999 * second), 8);
  require_all(coordination_at(p, 1.001 * second), 14);
  const auto f = compute_packing_fractions(p, RegionInset{});
  REQUIRE_THAT(f.sensor, WithinRel(pi * std::sqrt(3.0) / 8.0, tol::round_off));
}

TEST_CASE("simple cubic: CN 6, fraction pi/6", "[analysis][validation]") {
  SECTION("periodic") {
    const Packing p = periodic_lattice(Lattice::SimpleCubic, {5, 5, 5}, d);
    require_all(coordination_at(p, 0.0), 6);
    REQUIRE_THAT(compute_packing_fractions(p, {}).sensor, WithinRel(pi / 6.0, tol::round_off));
  }
  SECTION("closed block: sensor faces fall between layers, so the fraction is exact") {
    const Packing p = lattice_block(Lattice::SimpleCubic, {8, 8, 9}, d);
    const auto f = compute_packing_fractions(p, RegionInset{});
    REQUIRE_THAT(f.fill_height, WithinRel(9 * d, tol::round_off));
    REQUIRE_THAT(f.sensor, WithinRel(pi / 6.0, tol::geometry));
    REQUIRE_THAT(f.global, WithinRel(pi / 6.0, tol::round_off));
    require_all(coordination_at(p, 30e-6), 6);
  }
}

TEST_CASE("SC of L with an S at each cube centre: N_LL 6, N_LS 8, N_SL 8, N_SS 0",
          "[analysis][validation]") {
  const Packing p = periodic_sc_with_centres({4, 4, 4}, d);
  const Contacts contacts = find_contacts(p, 0.0);
  const Region sensor = compute_packing_fractions(p, {}).sensor_region;
  const Coordination c = compute_coordination(p, contacts, sensor, true);
  require_all(c.of(0, 0), 6);
  require_all(c.of(0, 1), 8);
  require_all(c.of(1, 0), 8);
  REQUIRE(c.of(1, 1).mean == 0.0);
  REQUIRE(c.of(1, 1).n == 64);
  // Windows: an L sees 6 of its 14 windows lead to L; every S window leads to L.
  const double rc = 15e-6;
  const Windows w = compute_windows(p, contacts, sensor, rc);
  REQUIRE_THAT(w.of(0, 0).fraction, WithinRel(6.0 / 14.0, tol::round_off));
  REQUIRE_THAT(w.of(0, 1).fraction, WithinRel(8.0 / 14.0, tol::round_off));
  REQUIRE_THAT(w.of(1, 0).fraction, WithinRel(1.0, tol::round_off));
  const double big_r = 0.5 * d;
  const double equal = std::sqrt(2 * big_r * rc + rc * rc) - rc;
  REQUIRE_THAT(w.of(0, 0).radius_min, WithinRel(equal, tol::geometry));
  REQUIRE_THAT(w.of(0, 0).radius_max, WithinRel(equal, tol::geometry));
  // The mixing measure of a perfect crystal: every L has 8 S, sd 0.
  const Mixing m = compute_mixing(p, c);
  REQUIRE_THAT(m.sd_percent, WithinAbs(0.0, tol::round_off));
}

TEST_CASE("two SC blocks separated by a gap: 2 components, no span", "[analysis][validation]") {
  // Two 6×6×6 blocks, the upper one lifted by 0.2 d: far beyond the 30 µm contact gap.
  auto stacked = [](double lift) {
    Packing lower = lattice_block(Lattice::SimpleCubic, {6, 6, 6}, d);
    Packing p = lower;
    for (std::size_t i = 0; i < lower.size(); ++i)
      p.add(lower.x[i] + Vec3(0, 0, 6 * d + lift), 0.5 * d, 0);
    p.container = Container::box(Vec3(6 * d, 6 * d, 12 * d + lift));
    return p;
  };
  AnalysisSettings settings;
  settings.gap = 30e-6;
  settings.parking_trials = 1;
  for (double lift : {0.2 * d, 0.0}) {
    const AnalysisResult a = analyze_packing(stacked(lift), settings, 1);
    REQUIRE(a.networks.size() == 2);
    REQUIRE(a.networks[1].first == "L-L");
    const NetworkStats& ll = a.networks[1].second;
    INFO("lift " << lift);
    REQUIRE(ll.components == (lift > 0 ? 2u : 1u));
    REQUIRE(ll.spans == (lift == 0.0));
    REQUIRE_THAT(ll.largest_fraction, WithinRel(lift > 0 ? 0.5 : 1.0, tol::round_off));
  }
}

TEST_CASE("periodic z: a network spans when it wraps onto its own image",
          "[analysis][validation]") {
  Packing full = periodic_lattice(Lattice::SimpleCubic, {4, 4, 5}, d);
  const Region sensor = compute_packing_fractions(full, {}).sensor_region;
  REQUIRE(compute_network(full, find_contacts(full, 0.0), std::nullopt, sensor).spans);
  // Remove one layer: still one cluster, but it no longer meets itself across the boundary.
  Packing cut;
  cut.container = full.container;
  cut.species_names = full.species_names;
  for (std::size_t i = 0; i < full.size(); ++i)
    if (full.x[i].z() < 4 * d) cut.add(full.x[i], full.r[i], 0);
  const NetworkStats s = compute_network(cut, find_contacts(cut, 0.0), std::nullopt, sensor);
  REQUIRE(s.components == 1);
  REQUIRE_FALSE(s.spans);
}
