// Copyright (c) 2026 the beadpack authors
// SPDX-License-Identifier: MIT
#pragma once

// Scenes at the edges of what the packers accept (issue 16, "Hard cases"), and the one
// verdict every case that packs must earn: every bead asked for, inside its container, none
// lost, no overlap beyond what the method may leave.

#include <catch2/catch.hpp>
#include <cstdint>
#include <sstream>
#include <string>

#include "core/Invariants.hpp"
#include "packers/Packer.hpp"
#include "scene/Population.hpp"
#include "scene/SceneFile.hpp"
#include "support/Tolerances.hpp"

namespace beadpack::test {

/// Soft spheres at rest: Hertz with E = 1e7 Pa under a column of ten 2 mm NaCl beads gives
/// δ ≈ (F / (4/3 E* √R))^(2/3) ≈ 3 µm ≈ 0.15 % of d (the conformance suite's bound); 1 %
/// leaves a six-fold margin and still catches a broken law or time step.
inline constexpr double soft_overlap_rel = 0.01;

/// A mono scene: a cylinder `vessel_diameter` × `height` (m), one species "A" of fixed
/// diameter `d` (m, NaCl density), `count` beads, a Hertz material (E = 1e7 Pa), then `extra`
/// (more TOML; a later key of [material] or [dem] goes in `material_extra` / `dem_extra`).
struct MonoScene {
  double vessel_diameter = 0.012;
  double height = 0.03;
  double d = 2e-3;
  std::size_t count = 20;
  std::string material_extra;  ///< lines inside [material]
  std::string dem_extra;       ///< lines inside [dem]
  std::string extra;           ///< further tables
  double restitution = 0.5;
  double friction = 0.3;

  std::string text() const {
    std::ostringstream s;
    s.precision(17);
    s << "name = \"hard\"\n[container]\nshape = \"cylinder\"\ndiameter = " << vessel_diameter
      << "\nheight = " << height << "\n[[species]]\nname = \"A\"\ndensity = 1660.0\n"
      << "diameter = { distribution = \"fixed\", value = " << d << " }\n"
      << "[composition]\nvolume_fractions = { A = 1.0 }\ncount = " << count << "\n"
      << "[material]\nnormal_model = \"hertz\"\nyoungs_modulus = 1.0e7\npoisson_ratio = 0.3\n"
      << "restitution = " << restitution << "\nfriction = " << friction
      << "\nwall_friction = " << friction << "\n"
      << material_extra << "[dem]\nsettle_speed = 5e-3\nsettle_window = 0.02\nmax_time = 3.0\n"
      << dem_extra << extra;
    return s.str();
  }
  Scene scene() const { return parse_scene(text(), "hard.toml"); }
};

/// Two species in a 12 mm × 30 mm cylinder: L of `d_large`, S of `d_large / ratio` (fixed
/// sizes, NaCl density), `count` beads with S taking `small_fraction` of the solid volume, the
/// Hertz material of test::MonoScene, then `extra` (more TOML tables).
inline Scene binary_scene(double ratio, double small_fraction, std::size_t count,
                          const std::string& extra = {}, double d_large = 2e-3) {
  MonoScene m;
  m.d = d_large;
  m.count = count;
  m.extra = extra;
  std::string text = m.text();
  const auto at = text.find("[composition]");
  std::ostringstream s;
  s.precision(17);
  s << "[[species]]\nname = \"S\"\ndensity = 1660.0\ndiameter = { distribution = \"fixed\", "
       "value = "
    << d_large / ratio << " }\n";
  text.insert(at, s.str());
  std::ostringstream fractions;
  fractions.precision(17);
  fractions << "volume_fractions = { A = " << 1.0 - small_fraction << ", S = " << small_fraction
            << " }";
  text.replace(text.find("volume_fractions = { A = 1.0 }"),
               std::string("volume_fractions = { A = 1.0 }").size(), fractions.str());
  return parse_scene(text, "hard.toml");
}

inline RunResult run_quietly(Method method, const Scene& scene, std::uint64_t seed = 1) {
  SilentProgress quiet;
  return run_method(method, scene, seed, quiet);
}

/// The verdict on a finished run: every bead the scene plans, none lost, a valid packing
/// (finite, inside its container), pair and wall overlaps within `overlap_rel` of the smaller
/// diameter, and the run's own overlap figure the true one.
inline void require_sound(const RunResult& result, const Scene& scene, double overlap_rel) {
  const Packing& p = result.packing;
  REQUIRE(p.size() == planned_count(scene));
  REQUIRE(result.info.particles_lost == 0);
  const auto problems = packing_problems(p);
  INFO((problems.empty() ? std::string() : problems.front()));
  REQUIRE(problems.empty());
  const double worst = max_overlap_rel(p);
  CHECK(worst <= overlap_rel);
  CHECK(max_wall_overlap_rel(p) <= overlap_rel);
  // Two code paths, one figure (tol::two_paths; an exact 0 on both sides when nothing touches).
  CHECK_THAT(result.info.max_overlap_rel, Catch::Matchers::WithinRel(worst, tol::two_paths) ||
                                              Catch::Matchers::WithinAbs(worst, tol::few_ulp));
}

}  // namespace beadpack::test
