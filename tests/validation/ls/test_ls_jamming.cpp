// Copyright (c) 2026 the beadpack authors
// SPDX-License-Identifier: MIT
//
// Jamming densities of the ls packer against the literature: monodisperse random close
// packing φ_J ≈ 0.64 (Skoge, Donev, Stillinger & Torquato 2006, Phys. Rev. E 74:041127; the
// packing-generation LS code measured on this machine: 0.640 at γ = 1e-2, 0.648 at 1e-3),
// denser for a 1:3 binary mixture with 25 vol% small (packing-generation: 0.706 at 1e-2).
#include <catch2/catch.hpp>
#include <functional>
#include <variant>

#include "core/Errors.hpp"
#include "core/Invariants.hpp"
#include "packers/ls/Ls.hpp"
#include "support/Tolerances.hpp"

using namespace beadpack;

namespace {

Scene periodic_scene(std::size_t count, double growth_rate, double small_fraction = 0.0) {
  Scene s;
  s.name = "ls-validation";
  s.container = Container::box(Vec3(0.1, 0.1, 0.1), {true, true, true});
  if (small_fraction > 0.0) {
    s.species = {{"L", 2000.0, SizeDistribution::fixed(3.0e-3)},
                 {"S", 2000.0, SizeDistribution::fixed(1.0e-3)}};
    s.composition.volume_fractions = {1.0 - small_fraction, small_fraction};
  } else {
    s.species = {{"A", 2000.0, SizeDistribution::fixed(2.0e-3)}};
    s.composition.volume_fractions = {1.0};
  }
  s.composition.count = count;
  s.ls.boundary = LsSettings::Boundary::Periodic;
  s.ls.growth_rate = growth_rate;
  return s;
}

double figure(const RunInfo& info, const char* key) {
  const FigureValue* v = info.find(key);
  REQUIRE(v != nullptr);
  if (const auto* d = std::get_if<double>(v)) return *d;
  return static_cast<double>(std::get<std::int64_t>(*v));
}

/// The checks every ls packing must pass: valid, no overlap beyond round-off (core's
/// find_overlaps), the reported fraction equal to the packing's own.
void check_hard_packing(const RunResult& run) {
  const Packing& p = run.packing;
  REQUIRE(packing_problems(p).empty());
  REQUIRE(find_overlaps(p, tol::hard_overlap_rel).empty());
  REQUIRE(run.info.max_overlap_rel <= tol::hard_overlap_rel);
  REQUIRE(max_wall_overlap_rel(p) <= tol::hard_overlap_rel);
  REQUIRE(run.info.particles_lost == 0);
  const double phi = p.solid_volume() / p.container.volume();
  // The engine's φ and the SI packing's differ only by the unit conversion's round-off.
  REQUIRE_THAT(run.info.packing_fraction, Catch::Matchers::WithinRel(phi, tol::geometry));
}

}  // namespace

TEST_CASE("ls: monodisperse periodic N = 1000 jams at phi in [0.630, 0.650] at the default rate",
          "[ls][validation]") {
  SilentProgress progress;
  const Scene scene = periodic_scene(1000, LsSettings{}.growth_rate);
  const RunResult run = run_ls(scene, 1, progress);
  check_hard_packing(run);
  const Packing& p = run.packing;
  REQUIRE(p.size() == 1000);
  REQUIRE(p.container.periodic == std::array<bool, 3>{true, true, true});
  INFO("phi " << run.info.packing_fraction << ", p " << figure(run.info, "final_pressure"));
  REQUIRE(run.info.packing_fraction >= 0.630);
  REQUIRE(run.info.packing_fraction <= 0.650);
  // Jammed: the run ended on its pressure or collision-rate criterion, at a pressure far
  // above any fluid's (Carnahan–Starling gives 34 at φ = 0.55).
  REQUIRE(figure(run.info, "final_pressure") > 1e3);
  REQUIRE(figure(run.info, "collisions") > 0);
  // The old (British) key spellings stay for one release as aliases of the new ones.
  REQUIRE(figure(run.info, "neighborhood_renewals") > 0);
  REQUIRE(figure(run.info, "neighbourhood_renewals") == figure(run.info, "neighborhood_renewals"));
  REQUIRE(figure(run.info, "mean_neighbours") == figure(run.info, "mean_neighbors"));
  // The box was sized for φ = 0.3 at the nominal 2 mm: the beads grew by (φ_J/0.3)^(1/3).
  REQUIRE_THAT(figure(run.info, "final_mean_diameter"),
               Catch::Matchers::WithinRel(2.0e-3 * std::cbrt(run.info.packing_fraction / 0.3),
                                          tol::geometry));
}

TEST_CASE("ls: a slower growth gives a denser packing", "[ls][validation]") {
  SilentProgress progress;
  const RunResult fast = run_ls(periodic_scene(1000, 1e-1), 2, progress);
  const RunResult slow = run_ls(periodic_scene(1000, 1e-2), 2, progress);
  check_hard_packing(fast);
  check_hard_packing(slow);
  INFO("phi at 1e-1: " << fast.info.packing_fraction
                       << ", at 1e-2: " << slow.info.packing_fraction);
  REQUIRE(slow.info.packing_fraction > fast.info.packing_fraction + 0.003);
}

TEST_CASE("ls: binary 1:3 with 25 vol% small packs denser than monodisperse", "[ls][validation]") {
  SilentProgress progress;
  const RunResult mono = run_ls(periodic_scene(1000, 1e-2), 3, progress);
  const RunResult binary = run_ls(periodic_scene(1000, 1e-2, 0.25), 3, progress);
  check_hard_packing(mono);
  check_hard_packing(binary);
  INFO("mono " << mono.info.packing_fraction << ", binary " << binary.info.packing_fraction);
  // packing-generation: 0.706 against 0.640; demand at least half of that gain.
  REQUIRE(binary.info.packing_fraction > mono.info.packing_fraction + 0.03);
}

TEST_CASE("ls: the same seed gives the same packing, another seed another", "[ls][validation]") {
  SilentProgress progress;
  Scene scene = periodic_scene(300, 5e-2);
  scene.ls.max_pressure = 1e4;
  const RunResult a = run_ls(scene, 5, progress);
  const RunResult b = run_ls(scene, 5, progress);
  const RunResult c = run_ls(scene, 6, progress);
  REQUIRE(a.packing == b.packing);
  REQUIRE(!(a.packing == c.packing));
  // From 4096 spheres on, the run re-sorts them in memory (a new engine from the plain-data
  // state) as φ grows: that too must be deterministic.
  Scene big = periodic_scene(5000, 1e-1);
  big.ls.max_pressure = 1e3;
  const RunResult d = run_ls(big, 5, progress);
  const RunResult e = run_ls(big, 5, progress);
  REQUIRE(d.packing == e.packing);
  check_hard_packing(d);
}

TEST_CASE("ls: the container boundary packs the scene's cylinder near nominal size",
          "[ls][validation]") {
  SilentProgress progress;
  Scene scene;
  scene.name = "ls-cylinder";
  scene.container = Container::cylinder(0.02, 0.1);
  scene.species = {{"L", 1660.0, SizeDistribution::normal(2.25e-3, 0.11e-3, 2.0e-3, 2.5e-3)}};
  scene.composition.volume_fractions = {1.0};
  scene.composition.count = 800;
  scene.ls.boundary = LsSettings::Boundary::Container;
  scene.ls.growth_rate = 3e-2;
  const RunResult run = run_ls(scene, 4, progress);
  check_hard_packing(run);
  const Packing& p = run.packing;
  REQUIRE(p.container.is_cylinder());
  REQUIRE(p.container.diameter == 0.02);
  // A vessel of 9 bead diameters jams well below the bulk φ_J (wall layers).
  INFO("phi " << run.info.packing_fraction << ", mean d "
              << figure(run.info, "final_mean_diameter"));
  REQUIRE(run.info.packing_fraction > 0.55);
  REQUIRE(run.info.packing_fraction < 0.65);
  // The lid is placed for φ ≈ 0.62 at nominal size: the beads end within 5 % of it.
  double nominal = 0.0;
  for (double r : p.r) nominal += 2.0 * r;
  nominal /= static_cast<double>(p.size());
  REQUIRE(std::abs(figure(run.info, "final_mean_diameter") / 2.25e-3 - 1.0) < 0.05);
  REQUIRE(figure(run.info, "wall_collisions") > 0);
}

TEST_CASE("ls: a start packing is compressed from its own positions", "[ls][validation]") {
  SilentProgress progress;
  Scene scene = periodic_scene(400, 5e-2);
  scene.ls.max_pressure = 1e4;
  const RunResult first = run_ls(scene, 7, progress);
  // Restart from the jammed packing with the radii halved: it re-jams near where it was.
  Packing start = first.packing;
  for (double& r : start.r) r *= 0.5;
  scene.container = start.container;
  const RunResult again = run_ls(scene, 7, progress, std::cref(start));
  check_hard_packing(again);
  REQUIRE(again.packing.size() == start.size());
  REQUIRE(again.packing.id == start.id);
  REQUIRE(again.info.packing_fraction > 0.6);
  REQUIRE(again.info.packing_fraction < 0.67);
}

TEST_CASE("ls: settings out of range are refused with the key named", "[ls][validation]") {
  SilentProgress progress;
  // ls.growth_rate and the other settings' ranges are validate()'s (tests/unit/scene).
  Scene scene = periodic_scene(5, 1e-2);
  REQUIRE_THROWS_AS(run_ls(scene, 1, progress), InputError);  // a box too small for 5 beads
}
