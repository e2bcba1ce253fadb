// Copyright (c) 2026 the beadpack authors
// SPDX-License-Identifier: MIT
#include <catch2/catch.hpp>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <numbers>
#include <sstream>
#include <string>

#include "io/LammpsDump.hpp"
#include "support/Files.hpp"
#include "support/Process.hpp"
#include "support/Tolerances.hpp"

using namespace beadpack;
using namespace beadpack::test;
using namespace beadpack::test::files;
using Catch::Matchers::Contains;
using Catch::Matchers::WithinRel;

namespace {
// 300 beads of 2 mm. The scene's box (1 cm) is smaller than the periodic box ls picks for
// them (1.6 cm at φ = 0.3), so a start placed in the scene's box cannot hold them.
constexpr const char* periodic_scene = R"(
name = "ls-from-periodic"
[container]
shape = "box"
size = [0.01, 0.01, 0.01]
periodic = [true, true, true]
[[species]]
name = "A"
density = 1660.0
diameter = { distribution = "fixed", value = 2.0e-3 }
[composition]
volume_fractions = { A = 1.0 }
count = 300
[ls]
boundary = "periodic"
max_pressure = 100.0
)";

double json_number(const std::filesystem::path& run_json, const char* key) {
  std::ifstream in(run_json);
  return nlohmann::json::parse(in).at(key).get<double>();
}
}  // namespace

TEST_CASE("a periodic ls run writes its box into packing.dump and continues in it with --from",
          "[cli][ls]") {
  TempDir dir;
  const auto scene = dir / "periodic.toml";
  write_text(scene, periodic_scene);
  const auto first = dir / "first";
  const auto run1 = run_beadpack(
      {"run", scene.string(), "--method", "ls", "--seed", "2", "--out", first.string(), "--quiet"});
  INFO(run1.err);
  REQUIRE(run1.exit_code == 0);

  const LammpsDump box1 = read_lammps_dump_frame(first / "packing.dump", {"A"});
  REQUIRE(box1.periodic == std::array<bool, 3>{true, true, true});
  // The side ls chose: N·(π/6)d³ / L³ = ls.initial_fraction (0.3 by default). The dump writes
  // the shortest round-trip form, so only cbrt's round-off separates the two.
  const double side = 2.0e-3 * std::cbrt(300.0 * std::numbers::pi / 6.0 / 0.3);
  for (int a = 0; a < 3; ++a) {
    REQUIRE(box1.lower[a] == 0.0);
    REQUIRE_THAT(box1.upper[a], WithinRel(side, tol::round_off));
  }
  REQUIRE(box1.packing.size() == 300);

  // Continued from the dump: the same box, the same spheres, and it jams where it was (both
  // stop at p = 100). Measured over seeds 2–6: the continued φ differs by at most 0.0021 and
  // φ varies by 0.003 between seeds, so 0.005 allows 2× the largest difference seen. A
  // different initial fraction makes sure the box is the dump's: a fresh start would pick
  // a box 1.14× wider.
  const auto second = dir / "second";
  const auto run2 = run_beadpack({"run", scene.string(), "--method", "ls", "--from",
                                  (first / "packing.dump").string(), "--set",
                                  "ls.initial_fraction=0.2", "--out", second.string(), "--quiet"});
  INFO(run2.err);
  REQUIRE(run2.exit_code == 0);
  const LammpsDump box2 = read_lammps_dump_frame(second / "packing.dump", {"A"});
  REQUIRE(box2.periodic == box1.periodic);
  REQUIRE(box2.lower == box1.lower);
  REQUIRE(box2.upper == box1.upper);
  REQUIRE(box2.packing.id == box1.packing.id);
  const double phi1 = json_number(first / "run.json", "packing_fraction");
  const double phi2 = json_number(second / "run.json", "packing_fraction");
  REQUIRE(std::abs(phi2 - phi1) < 0.005);
  REQUIRE(read_text(second / "packing.csv").starts_with("id,species,x,y,z,r"));

  // A dump whose box does not start at 0, with an atom a little past the upper face (LAMMPS
  // wraps atoms only when it rebuilds its lists): shifted and folded into the box.
  {
    Packing moved = box1.packing;
    for (auto& x : moved.x) x += Vec3::Constant(0.5);
    moved.x[0].x() += side;  // one period on: the same sphere, outside the box as written
    moved.container = Container::box(Vec3::Constant(side), {true, true, true});
    std::string dump = packing_to_dump(moved);
    // packing_to_dump writes the box as [0, side]: shift it to [0.5, 0.5 + side].
    const auto at = dump.find("ITEM: BOX BOUNDS");
    const auto atoms = dump.find("ITEM: ATOMS");
    std::ostringstream bounds;
    bounds.precision(17);
    bounds << "ITEM: BOX BOUNDS pp pp pp\n";
    for (int a = 0; a < 3; ++a) bounds << 0.5 << " " << 0.5 + box1.upper[a] << "\n";
    dump = dump.substr(0, at) + bounds.str() + dump.substr(atoms);
    write_text(dir / "shifted.dump", dump);
    const auto shifted = dir / "shifted";
    const auto run4 =
        run_beadpack({"run", scene.string(), "--method", "ls", "--from",
                      (dir / "shifted.dump").string(), "--out", shifted.string(), "--quiet"});
    INFO(run4.err);
    REQUIRE(run4.exit_code == 0);
    const LammpsDump box4 = read_lammps_dump_frame(shifted / "packing.dump", {"A"});
    REQUIRE(box4.lower == Vec3::Zero());
    for (int a = 0; a < 3; ++a)
      REQUIRE_THAT(box4.upper[a], WithinRel(box1.upper[a], tol::round_off));
    for (const auto& x : box4.packing.x) {
      for (int a = 0; a < 3; ++a) {
        REQUIRE(x[a] >= 0.0);
        REQUIRE(x[a] < box4.upper[a]);
      }
    }
  }

  // The CSV of the same run has no box: its spheres lie outside the scene's, and the message
  // names the way out; nothing is written.
  const auto third = dir / "third";
  const auto run3 =
      run_beadpack({"run", scene.string(), "--method", "ls", "--from",
                    (first / "packing.csv").string(), "--out", third.string(), "--quiet"});
  REQUIRE(run3.exit_code == 2);
  CHECK_THAT(run3.err, Contains("packing.dump"));
  CHECK_THAT(run3.err, Contains("container.size"));
  REQUIRE_FALSE(std::filesystem::exists(third));
}
