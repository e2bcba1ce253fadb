// Copyright (c) 2026 the beadpack authors
// SPDX-License-Identifier: MIT
//
// ls at the edges of its input (issue 16, "Hard cases"): too few beads for a periodic box
// (refused, the key named), two beads in a vessel (refused), a start at exact contact
// everywhere. [slow][hard]: out of the fast loop.
#include <catch2/catch.hpp>
#include <cmath>
#include <functional>
#include <numbers>
#include <string>
#include <variant>

#include "HardCases.hpp"
#include "core/Errors.hpp"

using namespace beadpack;
using Catch::Matchers::Contains;

TEST_CASE("ls hard case: a periodic box barely larger than one sphere is refused",
          "[ls][slow][hard]") {
  // N beads make a box of side (N π/6 / φ0)^(1/3) d; for N = 1 and 2 it is under 2 d, where a
  // sphere would meet its own image.
  for (const std::size_t n : {1, 2}) {
    DYNAMIC_SECTION("count " << n) {
      test::MonoScene m;
      m.count = n;
      m.extra = "[ls]\nboundary = \"periodic\"\n";
      const Scene scene = m.scene();
      REQUIRE_THROWS_AS(test::run_quietly(Method::Ls, scene), InputError);
      REQUIRE_THROWS_WITH(test::run_quietly(Method::Ls, scene),
                          Contains("ls.boundary = periodic") && Contains("composition.count"));
    }
  }
}

TEST_CASE("ls hard case: two beads in a vessel are refused before the work", "[ls][slow][hard]") {
  // The lid sits where the beads would fill the vessel at the jamming guess φ = 0.62: for two
  // 2 mm beads in a 12 mm cylinder, h = 2 (π/6) d³ / (0.62 π (6 mm)²) = 0.12 mm, far below
  // two diameters. The vessel is wide enough (six beads): the message must blame the lid and
  // the count, not the width, and give the count that lifts the lid to two diameters,
  // N = 2 · 2 d · 0.62 π R² / ((π/6) d³) = 66.96 → 67.
  test::MonoScene m;
  m.count = 2;
  const Scene scene = m.scene();
  REQUIRE_THROWS_AS(test::run_quietly(Method::Ls, scene), InputError);
  REQUIRE_THROWS_WITH(test::run_quietly(Method::Ls, scene),
                      Contains("composition.count = 2:") && Contains("ls.boundary = container") &&
                          Contains("lower than two of the largest beads (0.004 m)") &&
                          Contains("raise composition.count to at least 67") && !Contains("wide") &&
                          !Contains("narrower"));
  // 67 beads lift it there, and they pack: from a random start at φ = 0.2, since at the
  // default 0.3 random placement finds no room in a layer only 2.5 start diameters tall (its
  // own error, naming ls.initial_fraction).
  m.count = 67;
  m.extra = "[ls]\ninitial_fraction = 0.2\n";
  const Scene lifted = m.scene();
  test::require_sound(test::run_quietly(Method::Ls, lifted), lifted, tol::hard_overlap_rel);
  m.extra.clear();
  // A vessel narrower than two beads is the width's fault, named by its key.
  m.vessel_diameter = 1.5 * m.d;
  m.count = 200;
  m.height = 0.5;
  REQUIRE_THROWS_WITH(test::run_quietly(Method::Ls, m.scene()),
                      Contains("container.diameter") && Contains("narrower than two"));
}

TEST_CASE("ls hard case: a start where every neighbour pair is at exact contact",
          "[ls][slow][hard]") {
  // A simple cubic lattice of 5 × 5 × 5 spheres of diameter d = 2⁻⁹ m (a power of two: every
  // centre and every contact distance is exact) filling a periodic box of side 5 d: each
  // sphere touches six neighbours exactly. ls must scale the start apart, grow and jam
  // without an overlap beyond round-off.
  const double d = 1.0 / 512.0;
  const int side = 5;
  Packing start;
  start.container = Container::box(Vec3::Constant(side * d), {true, true, true});
  start.species_names = {"A"};
  for (int i = 0; i < side; ++i)
    for (int j = 0; j < side; ++j)
      for (int k = 0; k < side; ++k) start.add(d * Vec3(i + 0.5, j + 0.5, k + 0.5), 0.5 * d, 0);
  REQUIRE(max_overlap_rel(start) == 0.0);
  test::MonoScene m;
  m.d = d;
  m.count = start.size();
  m.extra = "[ls]\nboundary = \"periodic\"\n";
  const Scene scene = m.scene();
  SilentProgress quiet;
  RunOptions options;
  options.start = std::cref(start);
  const RunResult result = run_method(Method::Ls, scene, 1, quiet, options);
  test::require_sound(result, scene, tol::hard_overlap_rel);
  // Jammed: the reduced pressure limit ends it in a dense state, far above the start's
  // φ = π/6 ≈ 0.524 and below the densest packing π/√18 ≈ 0.7405 (Hales 2005).
  CHECK(result.info.packing_fraction > std::numbers::pi / 6.0);
  CHECK(result.info.packing_fraction < std::numbers::pi / std::sqrt(18.0));
}

namespace {

std::string stopped_by(const RunResult& result) {
  const auto* figure = result.info.find("stopped_by");
  return figure ? std::get<std::string>(*figure) : std::string();
}

}  // namespace

TEST_CASE("ls hard case: size ratio 10", "[ls][slow][hard]") {
  // 2 mm and 0.2 mm beads, S 1 % of the solid: N_S / N_L = (0.01 / 0.99) · 10³ ≈ 10, so 80 L
  // and 808 S in a periodic box (fewer large beads make a box too small for their
  // neighborhoods; the vessel's lid would sit below two of them). The small beads move
  // through the large ones' gaps; the neighborhoods and the cell grid hold both sizes. It
  // must jam (stopped by pressure or collision rate, not frozen or out of events) with no
  // overlap beyond round-off.
  const Scene scene = test::binary_scene(10.0, 0.01, 888, "[ls]\nboundary = \"periodic\"\n");
  const RunResult result = test::run_quietly(Method::Ls, scene);
  test::require_sound(result, scene, tol::hard_overlap_rel);
  const std::string stop = stopped_by(result);
  CHECK((stop == "pressure" || stop == "collision_rate"));
  // A binary random packing of size ratio 10 with 1 % small jams near the large beads' own
  // random close packing (≈ 0.64); the small ones fill little. Below the densest packing of
  // equal spheres π/√18 ≈ 0.7405 (Hales 2005) and above random loose packing ≈ 0.55.
  CHECK(result.info.packing_fraction > 0.55);
  CHECK(result.info.packing_fraction < std::numbers::pi / std::sqrt(18.0));
}

TEST_CASE("ls hard case: very slow growth crystallises without stalling", "[ls][slow][hard]") {
  // 108 equal spheres (an fcc 3 × 3 × 3 cell count) in a periodic box grown at 1e-3, ten
  // times slower than the default: slow compression lets the fluid order (Skoge et al. 2006,
  // Phys. Rev. E 74:041127: the jamming density of monodisperse LS rises as the growth rate
  // falls, towards crystals), and near the crystal's density the collision rate climbs
  // steeply. The run must end by its own stop rules (pressure or collision rate), not stall
  // or freeze, denser than the same start grown at the default rate and at most fcc's π/√18
  // (Hales 2005). Measured (seed 1): 0.646 at 1e-2, 0.665 at 1e-3, 0.689 at 1e-4 (11 s, too
  // slow for this suite).
  test::MonoScene m;
  m.count = 108;
  m.extra = "[ls]\nboundary = \"periodic\"\ngrowth_rate = 1.0e-2\n";
  const Scene fast = m.scene();
  m.extra = "[ls]\nboundary = \"periodic\"\ngrowth_rate = 1.0e-3\n";
  const Scene slow = m.scene();
  const RunResult quick = test::run_quietly(Method::Ls, fast);
  const RunResult result = test::run_quietly(Method::Ls, slow);
  test::require_sound(result, slow, tol::hard_overlap_rel);
  const std::string stop = stopped_by(result);
  CHECK((stop == "pressure" || stop == "collision_rate"));
  CHECK(result.info.packing_fraction > quick.info.packing_fraction);
  // Above random close packing (≈ 0.64): the slow run has ordered.
  CHECK(result.info.packing_fraction > 0.65);
  CHECK(result.info.packing_fraction <= std::numbers::pi / std::sqrt(18.0) * (1 + tol::round_off));
}
