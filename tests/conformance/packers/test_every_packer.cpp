// Copyright (c) 2026 the beadpack authors
// SPDX-License-Identifier: MIT
//
// Written once, run against every packer (OpenMM's shared test bodies): the contract of
// packers/Packer.hpp that the analysis and the command line rely on.
#include <catch2/catch.hpp>
#include <string>

#include "analysis/Analysis.hpp"
#include "core/Invariants.hpp"
#include "packers/Packer.hpp"
#include "scene/Population.hpp"
#include "scene/SceneFile.hpp"
#include "support/SceneText.hpp"
#include "support/Tolerances.hpp"

using namespace beadpack;
using Catch::Matchers::WithinRel;

namespace {

// A small binary bed (size ratio ~3, 10 vol% small: ~125 L and ~375 S beads, ~12 mm deep)
// that every packer finishes in seconds.
const std::string small_scene =
    test::paper_binary_scene_opening("conformance", 0.012, 0.04) + R"([composition]
volume_fractions = { L = 0.9, S = 0.1 }
count = 500
[material]
normal_model = "hertz"
youngs_modulus = 1.0e7
restitution = 0.5
friction = 0.3
wall_friction = 0.3
rolling_friction = 0.02
[analysis]
sensor_inset = { wall = 0.5, base = 1.0, top = 1.0 }
)";

// The largest overlap each kind of method may leave, relative to the smaller diameter.
double allowed_overlap(Method m) {
  // Hard spheres and exact geometry: round-off only (tol::hard_overlap_rel says why).
  if (m != Method::Dem) return tol::hard_overlap_rel;
  // Soft spheres at rest under gravity: Hertz with E = 1e7 Pa under a 10-bead column of 2 mm
  // NaCl beads gives δ ≈ (F / (4/3 E* √R))^(2/3) ≈ 3 µm ≈ 0.15% of d; 1% leaves 6× margin.
  return 0.01;
}

RunResult run(Method m, const Scene& scene, std::uint64_t seed) {
  SilentProgress quiet;
  return run_method(m, scene, seed, quiet);
}

bool same_packing(const Packing& a, const Packing& b) {
  return a.size() == b.size() && a.r == b.r && a.species == b.species && a.x == b.x;
}

}  // namespace

TEST_CASE("every packer keeps the packer contract", "[conformance][slow]") {
  const Scene scene = parse_scene(small_scene, "conformance.toml");
  for (Method m : {Method::Deposition, Method::Ls, Method::Dem}) {
    const std::string name(method_name(m));
    DYNAMIC_SECTION(name) {
      const Scene before = scene;
      const RunResult result = run(m, scene, 7);
      const Packing& p = result.packing;
      INFO(name);
      // The input is not mutated.
      REQUIRE(scene == before);
      // Every bead the scene asks for, none lost, all valid and inside.
      REQUIRE(p.size() == planned_count(scene));
      REQUIRE(result.info.particles_lost == 0);
      REQUIRE(packing_problems(p).empty());
      REQUIRE(p.species_names == std::vector<std::string>{"L", "S"});
      REQUIRE(result.info.method == name);
      // No overlap beyond what the method may leave, and the reported figure is the true one.
      const double worst = max_overlap_rel(p);
      CHECK(worst <= allowed_overlap(m));
      CHECK_THAT(result.info.max_overlap_rel, WithinRel(worst, tol::two_paths) ||
                                                  Catch::Matchers::WithinAbs(worst, tol::few_ulp));
      // The method's own φ is the analysis' figure of the kind it names.
      const FigureValue* kind = result.info.find("packing_fraction_kind");
      REQUIRE(kind != nullptr);
      const auto& kind_name = std::get<std::string>(*kind);
      const AnalysisResult analysis = analyze_packing(p, scene.analysis, 7);
      // "container": the solid over the whole container (ls jams under a lid at the top).
      const double expected = kind_name == "global"   ? analysis.fractions.global
                              : kind_name == "sensor" ? analysis.fractions.sensor
                                                      : p.solid_volume() / p.container.volume();
      REQUIRE((kind_name == "global" || kind_name == "sensor" || kind_name == "container"));
      INFO("kind " << kind_name);
      // Same definition, different code paths: agreement to round-off of the volume sums.
      CHECK_THAT(result.info.packing_fraction, WithinRel(expected, tol::two_paths));
      // Same seed, same packing, bit for bit; another seed, another packing.
      REQUIRE(same_packing(run(m, scene, 7).packing, p));
      REQUIRE_FALSE(same_packing(run(m, scene, 8).packing, p));
    }
  }
}

// No "packings do not depend on the thread count" case here: deposition and ls have no
// threaded path, and the DEM's (the pair loop, above dem::SolverConfig::parallel_min_particles
// beads) is tested where that threshold can be lowered: "1 and 2 threads give bit-identical
// trajectories" in tests/validation/dem/test_determinism.cpp. This scene would run serially.
