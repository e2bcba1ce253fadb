// Copyright (c) 2026 the beadpack authors
// SPDX-License-Identifier: MIT
//
// Issue 16's input checks at the command line, each as a new user met it: exit 2 with the
// key, the value and what is allowed, before any work, and nothing left behind.
#include <unistd.h>

#include <catch2/catch.hpp>
#include <chrono>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "support/Files.hpp"
#include "support/Process.hpp"
#include "support/SceneText.hpp"

using namespace beadpack::test;
using namespace beadpack::test::files;
using Catch::Matchers::Contains;
using Catch::Matchers::StartsWith;

namespace {
const std::string quick = std::string(BEADPACK_SOURCE_DIR) + "/experiments/scenes/quick.toml";

// Refused up front, so within seconds whatever the method; a run that packed first (dem's
// 16 s before, issue 16) would take far longer on the shared machine.
constexpr double refusal_seconds = 5.0;

struct Timed {
  CommandResult result;
  double seconds = 0.0;
};

Timed timed(const std::vector<std::string>& args) {
  const auto start = std::chrono::steady_clock::now();
  Timed t;
  t.result = run_beadpack(args);
  t.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return t;
}

void check_refused(const CommandResult& r, const std::string& expect) {
  INFO(r.err);
  CHECK(r.exit_code == 2);
  CHECK_THAT(r.err, StartsWith("beadpack: "));
  CHECK_THAT(r.err, Contains(expect));
  CHECK_THAT(r.err, !Contains("internal error"));
}
}  // namespace

TEST_CASE("a scene name that would leave the output folder is refused with exit 2", "[cli]") {
  // Without --out the folder is runs/<name>-<method>-<seed>, relative to the working folder.
  // runs/../x-deposition-1 is x-deposition-1 beside runs/, out of the folder runs are kept in.
  const std::filesystem::path escaped = "beadpack-name-check-deposition-1";
  std::filesystem::remove_all(escaped);
  for (const std::string name : {"../beadpack-name-check", "/abs", "-x", "..", "a\\b"}) {
    INFO(name);
    const auto r = run_beadpack(
        {"run", quick, "--method", "deposition", "--set", "name=\"" + name + "\"", "--quiet"});
    check_refused(r, "name");
    CHECK_THAT(r.err, Contains("allowed: 1 to 100 characters"));
  }
  CHECK_FALSE(std::filesystem::exists(escaped));
  std::filesystem::remove_all(escaped);  // what today's main wrote there
}

TEST_CASE("a seed is a whole number from 0 to 2^64 - 1: anything else is refused with exit 2",
          "[cli]") {
  TempDir dir;
  for (const std::string seed : {"-1", "18446744073709551616", "1e23", "1.5", "0x10", "+3", " 5",
                                 "", "99999999999999999999"}) {
    INFO("seed '" << seed << "'");
    check_refused(run_beadpack({"run", quick, "--method", "deposition", "--seed", seed, "--out",
                                (dir / "run").string(), "--quiet"}),
                  "--seed");
    check_refused(run_beadpack({"compare", quick, "--methods", "deposition", "--seeds", "1",
                                "--seed", seed, "--out", (dir / "compare").string(), "--quiet"}),
                  "--seed");
  }
  CHECK_FALSE(std::filesystem::exists(dir / "run"));
  CHECK_FALSE(std::filesystem::exists(dir / "compare"));
  // The largest seed runs and is recorded as given.
  const auto r = run_beadpack({"run", quick, "--method", "deposition", "--seed",
                               "18446744073709551615", "--out", (dir / "run").string(), "--quiet"});
  INFO(r.err);
  REQUIRE(r.exit_code == 0);
  const auto run = nlohmann::json::parse(read_text(dir / "run" / "run.json"));
  CHECK(run["seed"].get<std::uint64_t>() == 18446744073709551615ULL);
  // compare --seeds 0: a short message naming the flag and its range.
  const auto zero =
      run_beadpack({"compare", quick, "--seeds", "0", "--out", (dir / "zero").string(), "--quiet"});
  check_refused(zero, "--seeds");
  CHECK_THAT(zero.err, Contains("10000"));
  CHECK(zero.err.size() < 200);
}

TEST_CASE("an overfull vessel is refused before any packing, by every method", "[cli]") {
  TempDir dir;
  // 3,000 of quick.toml's beads in a 12 mm × 30 mm vessel: a bed of at least 6.9 cm.
  for (const char* method : {"dem", "deposition", "ls"}) {
    INFO(method);
    const auto out = dir / method;
    const Timed t = timed({"run", quick, "--method", method, "--set", "composition.count=3000",
                           "--set", "container.diameter=0.012", "--set", "container.height=0.03",
                           "--out", out.string(), "--quiet"});
    check_refused(t.result, "container.height");
    CHECK_THAT(t.result.err, Contains("quick.toml") && Contains("composition.count"));
    CHECK(t.seconds < refusal_seconds);
    CHECK_FALSE(std::filesystem::exists(out));
  }
  // Between the estimate and ls's own lid: 1,330 beads of 2 mm in quick.toml's 15 mm × 50 mm
  // vessel fill N (π/6) d³ / (φ π R²) = 49.3 mm at φ = 0.64 but 50.9 mm at ls's 0.62, where
  // ls puts its lid: refused by ls before it starts (spheres above the vessel, issue 16).
  write_text(dir / "lid.toml", R"(name = "lid"
[container]
shape = "cylinder"
diameter = 0.015
height = 0.05
[[species]]
name = "A"
density = 1660.0
diameter = { distribution = "fixed", value = 2.0e-3 }
[composition]
volume_fractions = { A = 1.0 }
count = 1330
)");
  const Timed lid = timed({"run", (dir / "lid.toml").string(), "--method", "ls", "--out",
                           (dir / "lid").string(), "--quiet"});
  check_refused(lid.result, "container.height");
  CHECK_THAT(lid.result.err, Contains("lid"));
  CHECK(lid.seconds < refusal_seconds);
  CHECK_FALSE(std::filesystem::exists(dir / "lid"));
  // fill_height above the vessel: refused too (the scene's own rule).
  std::string text = read_text(quick);
  text.replace(text.find("count = 800"), 11, "fill_height = 0.06");
  write_text(dir / "fill.toml", text);
  check_refused(run_beadpack({"run", (dir / "fill.toml").string(), "--method", "deposition",
                              "--out", (dir / "fill").string(), "--quiet"}),
                "composition.fill_height");
  CHECK_FALSE(std::filesystem::exists(dir / "fill"));
}

TEST_CASE("a --from packing of another count than the scene's is refused", "[cli][ls]") {
  TempDir dir;
  // Three beads on the floor of quick.toml's vessel; the scene asks for 800.
  write_text(dir / "three.csv",
             "id,species,x,y,z,r\n1,L,0,0,0.0012,0.001\n2,L,0.003,0,0.0012,0.001\n"
             "3,L,-0.003,0,0.0012,0.001\n");
  const auto out = dir / "out";
  const auto r = run_beadpack({"run", quick, "--method", "ls", "--from",
                               (dir / "three.csv").string(), "--out", out.string(), "--quiet"});
  check_refused(r, "composition.count");
  CHECK_THAT(r.err, Contains("holds 3 spheres") && Contains("800"));
  CHECK_FALSE(std::filesystem::exists(out));

  // A start larger than the scene's count: refused the same way, not recorded as 800 ...
  const auto big = dir / "big";
  REQUIRE(run_beadpack({"run", quick, "--method", "deposition", "--set", "composition.count=900",
                        "--out", big.string(), "--quiet"})
              .exit_code == 0);
  const auto larger =
      run_beadpack({"run", quick, "--method", "ls", "--from", (big / "packing.csv").string(),
                    "--out", out.string(), "--quiet"});
  check_refused(larger, "composition.count");
  CHECK_THAT(larger.err, Contains("holds 900 spheres") && Contains("is 800") &&
                             Contains("--set composition.count=900"));
  CHECK_FALSE(std::filesystem::exists(out));
  // ... and reconciled by the count it names: run.json's scene then has the packing's count.
  const auto reconciled =
      run_beadpack({"run", quick, "--method", "ls", "--from", (big / "packing.csv").string(),
                    "--set", "composition.count=900", "--out", out.string(), "--quiet"});
  INFO(reconciled.err);
  REQUIRE(reconciled.exit_code == 0);
  const auto run = nlohmann::json::parse(read_text(out / "run.json"));
  CHECK(run["particles"] == 900);
  CHECK(run["scene"]["composition"]["count"] == 900);
}

TEST_CASE("bad values exit 2 naming the key, not as internal errors", "[cli]") {
  TempDir dir;
  const std::vector<std::pair<std::string, std::string>> cases = {
      {"dem.gravity=1e308", "dem.gravity"},
      {"container.height=1e308", "container.height"},
      {"species.L.density=1e308", "species[0].density"},
      {"container.diameter=1e308", "container.diameter"},
      {"ls.growth_rate=1e308", "ls.growth_rate"},
      {"species.L.name=\"L\\nx\"", "species[0].name"},
  };
  for (const auto& [set, key] : cases) {
    INFO(set);
    const auto out = dir / "out";
    const Timed t =
        timed({"run", quick, "--method", "dem", "--set", set, "--out", out.string(), "--quiet"});
    check_refused(t.result, key);
    CHECK_THAT(t.result.err, Contains("allowed"));
    // The value came from --set: the message says so rather than blaming the file.
    CHECK_THAT(t.result.err, Contains("--set " + set));
    CHECK(t.seconds < refusal_seconds);
    CHECK_FALSE(std::filesystem::exists(out));
  }
}

TEST_CASE("a scene that cannot give a sensor region or a CSV is refused before the work", "[cli]") {
  TempDir dir;
  // 300 beads fill quick.toml's vessel to at most 5 mm (φ 0.55); the default insets need 4
  // largest diameters, 8–10 mm. Every method refuses at once and writes nothing.
  for (const char* method : {"dem", "deposition", "ls"}) {
    INFO(method);
    const auto out = dir / method;
    const Timed t = timed({"run", quick, "--method", method, "--set", "composition.count=300",
                           "--out", out.string(), "--quiet"});
    check_refused(t.result, "analysis.sensor_inset");
    CHECK_THAT(t.result.err, Contains("at most about"));
    CHECK(t.seconds < refusal_seconds);
    CHECK_FALSE(std::filesystem::exists(out));
  }
  // A species name that CSV cannot hold: refused before the packer runs, no folder left.
  const auto out = dir / "csv";
  const auto r =
      run_beadpack({"run", quick, "--method", "deposition", "--set", "species.S.name=\"L,x\"",
                    "--set", "composition.volume_fractions={ L = 0.9, \"L,x\" = 0.1 }", "--out",
                    out.string(), "--quiet"});
  check_refused(r, "species[1].name");
  CHECK_FALSE(std::filesystem::exists(out));
  // compare where no method can run leaves no folder either.
  const auto compare_out = dir / "compare";
  const auto c =
      run_beadpack({"compare", quick, "--methods", "deposition,ls", "--seeds", "1", "--set",
                    "composition.count=300", "--out", compare_out.string(), "--quiet"});
  check_refused(c, "no method produced a run");
  CHECK_FALSE(std::filesystem::exists(compare_out));
  // And sweep, when no point can run.
  write_text(dir / "sweep.toml", "scene = \"" + quick + R"("
methods = ["deposition", "ls"]
seeds = 1
set = ["composition.count=300"]
[[parameter]]
key = "material.friction"
values = [0.3, 0.5]
)");
  const auto sweep_out = dir / "sweep";
  const auto w = run_beadpack(
      {"sweep", (dir / "sweep.toml").string(), "--out", sweep_out.string(), "--quiet"});
  check_refused(w, "no run of the sweep finished");
  CHECK_THAT(w.err, Contains("analysis.sensor_inset"));
  CHECK_FALSE(std::filesystem::exists(sweep_out));
}

TEST_CASE("a bed the estimate lets through but too shallow for the sensor keeps its packing",
          "[cli]") {
  TempDir dir;
  // Issue 16's case, shallower: quick.toml's 1:3 mixture (2.25 and 0.75 mm, about one L to
  // three S by number) in a box 20 large diameters wide (45 mm). 5,500 beads make a bed of
  // about 8.4 mm at the estimate's loosest φ = 0.55, above the 8 mm the default insets take
  // at the smallest largest bead (2 mm), so the run starts; deposition's fill height (the
  // mean top of its top layer) is 9.5 mm, below the 10 mm the insets take at the largest
  // bead drawn (2.5 mm). The packing is kept, the sensor figures are null and report.json
  // and stderr warn. (10,000 beads, the issue's own case, give a 16 mm bed and a sensor.)
  const auto out = dir / "shallow";
  const auto r = run_beadpack({"run", quick, "--method", "deposition", "--set",
                               "container={ shape = \"box\", size = [0.045, 0.045, 0.1] }", "--set",
                               "composition.count=5500", "--out", out.string(), "--quiet"});
  INFO(r.err);
  REQUIRE(r.exit_code == 0);
  CHECK_THAT(r.err, StartsWith("beadpack: warning: analysis.sensor_inset"));
  for (const char* name : {"packing.csv", "packing.dump", "packing.vtk", "run.json"})
    CHECK(std::filesystem::exists(out / name));
  const auto report = nlohmann::json::parse(read_text(out / "report.json"));
  CHECK(report["packing_fraction"]["sensor"].is_null());
  CHECK(report["packing_fraction"]["species"]["L"]["sensor"].is_null());
  CHECK(report["packing_fraction"]["global"].is_number());
  CHECK_FALSE(report.contains("coordination"));
  REQUIRE(report["warnings"].size() == 1);
  CHECK_THAT(report["warnings"][0].get<std::string>(),
             Contains("leaves no sensor region") && Contains("the packing is kept"));
}

TEST_CASE("a species the fractions ask for but the count leaves out is refused", "[cli]") {
  TempDir dir;
  const auto scene = dir / "vanish.toml";
  write_text(scene, paper_binary_scene_opening("vanish", 0.015, 0.05,
                                               "{ distribution = \"fixed\", value = 1.0e-4 }") +
                        "[composition]\nvolume_fractions = { L = 0.9, S = 0.1 }\ncount = 400\n");
  const auto r = run_beadpack(
      {"run", scene.string(), "--method", "deposition", "--out", (dir / "o").string(), "--quiet"});
  check_refused(r, "L 0, S 400");
  CHECK_FALSE(std::filesystem::exists(dir / "o"));
}

TEST_CASE("messages: sweep of a folder, unknown sweep metrics, CLI errors, reused --out",
          "[cli][sweep]") {
  TempDir dir;
  check_refused(run_beadpack({"sweep", dir.path().string(), "--out", (dir / "s").string()}),
                "expects a sweep file");
  // Unknown metrics are found before the first run: at once, no folder.
  write_text(dir / "sweep.toml", "name = \"typo\"\nscene = \"" + quick +
                                     "\"\nmethods = [\"deposition\"]\nseeds = 1\n"
                                     "metrics = [\"packing_fractoin.sensor\"]\n"
                                     "[[parameter]]\nkey = \"composition.count\"\n"
                                     "values = [800, 900]\n");
  const Timed typo =
      timed({"sweep", (dir / "sweep.toml").string(), "--out", (dir / "typo").string(), "--quiet"});
  check_refused(typo.result, "packing_fractoin.sensor");
  CHECK(typo.seconds < refusal_seconds);
  CHECK_FALSE(std::filesystem::exists(dir / "typo"));
  // A flag CLI11 refuses is reported in beadpack's form, exit 2.
  check_refused(run_beadpack({"run", quick, "--threads", "0"}), "--threads");

  // A non-empty --out is refused unless --overwrite, which removes an earlier run's folders.
  const auto out = dir / "compare";
  const auto stale = out / "deposition" / "seed-9";
  std::filesystem::create_directories(stale);
  write_text(stale / "report.json", "{}\n");
  const std::vector<std::string> compare = {"compare",    quick,        "--methods",
                                            "deposition", "--seeds",    "1",
                                            "--out",      out.string(), "--quiet"};
  const auto refused = run_beadpack(compare);
  check_refused(refused, "--overwrite");
  CHECK(std::filesystem::exists(stale / "report.json"));
  std::vector<std::string> again = compare;
  again.push_back("--overwrite");
  const auto r = run_beadpack(again);
  INFO(r.err);
  REQUIRE(r.exit_code == 0);
  CHECK_FALSE(std::filesystem::exists(stale));
  CHECK(std::filesystem::exists(out / "deposition" / "seed-1" / "report.json"));
  CHECK(std::filesystem::exists(out / "compare.json"));
}

TEST_CASE("a count that cannot fit this machine's memory is refused before the work", "[cli]") {
  // 10^8 of quick.toml's beads (the largest count a scene may ask for) fit a vessel 1 m wide
  // and 1 m tall (a bed of 0.33 m at φ 0.64), but need at least 10^8 × 400 B = 40 GB.
  const double memory = static_cast<double>(::sysconf(_SC_PHYS_PAGES)) *
                        static_cast<double>(::sysconf(_SC_PAGE_SIZE));
  if (memory >= 4e10) {
    WARN("this machine holds 10^8 beads' 40 GB: nothing to refuse");
    return;
  }
  TempDir dir;
  const Timed t = timed({"run", quick, "--method", "deposition", "--set",
                         "composition.count=100000000", "--set", "container.diameter=1", "--set",
                         "container.height=1", "--out", (dir / "o").string(), "--quiet"});
  check_refused(t.result, "GB of memory");
  CHECK_THAT(t.result.err, Contains("composition.count"));
  CHECK(t.seconds < refusal_seconds);
  CHECK_FALSE(std::filesystem::exists(dir / "o"));
}
