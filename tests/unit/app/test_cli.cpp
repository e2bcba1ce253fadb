// Copyright (c) 2026 the beadpack authors
// SPDX-License-Identifier: MIT
#include <catch2/catch.hpp>
#include <filesystem>
#include <string>

#include "support/Files.hpp"
#include "support/Process.hpp"

using namespace beadpack::test;
using namespace beadpack::test::files;
using Catch::Matchers::Contains;

namespace {
const std::string quick = std::string(BEADPACK_SOURCE_DIR) + "/experiments/scenes/quick.toml";
}

TEST_CASE("help and version", "[cli]") {
  const auto help = run_beadpack({"--help"});
  REQUIRE(help.exit_code == 0);
  for (const char* sub : {"run", "analyze", "compare", "sweep", "regress", "bench"}) {
    CHECK_THAT(help.out, Contains(sub));
    const auto sub_help = run_beadpack({sub, "--help"});
    INFO(sub);
    CHECK(sub_help.exit_code == 0);
    CHECK_THAT(sub_help.out, Contains("Usage"));
  }
  const auto run_help = run_beadpack({"run", "--help"});
  for (const char* flag : {"--method", "--seed", "--out", "--set", "--quiet", "--resume"}) {
    CHECK_THAT(run_help.out, Contains(flag));
  }
  const auto version = run_beadpack({"--version"});
  REQUIRE(version.exit_code == 0);
  CHECK_THAT(version.out, Contains("beadpack 0."));
  CHECK_THAT(version.out, Contains("revision"));
}

TEST_CASE("bad input gives exit 2, names the key, and writes nothing", "[cli]") {
  TempDir dir;
  struct Case {
    std::vector<std::string> args;
    std::string expect;
  };
  const std::string dump = data_file("liggghts-pour-18mm.dump").string();
  const auto bad_scene = dir / "bad.toml";
  std::string text = read_text(quick);
  text.replace(text.find("settle_speed"), 12, "settle_sped");
  write_text(bad_scene, text);
  const std::vector<Case> cases = {
      {{"run", bad_scene.string()}, "dem.settle_sped"},
      {{"run", quick, "--set", "material.restitution=1.5"}, "material.restitution"},
      {{"run", quick, "--set", "composition.count=0"}, "composition.count"},
      {{"run", quick, "--set", "container.shape=sphere"}, "container.shape"},
      {{"run", (dir / "missing.toml").string()}, "missing.toml"},
      {{"run", quick, "--method", "monte-carlo"}, "--method"},
      {{"run", quick, "--seed", "minus-one"}, "--seed"},
      {{"run", "--resume", (dir / "nowhere").string()}, "resume"},
      {{"frobnicate"}, "frobnicate"},
      {{"analyze", dump, "--container", "cone:1"}, "--container"},
      {{"analyze", dump, "--container", "cylinder:-1,2"}, "--container"},
      {{"analyze", dump, "--container", "cylinder:0.018,0.065", "--gap", "-1"}, "--gap"},
      {{"analyze", dump}, "--container"},
      {{"analyze", (dir / "none.csv").string(), "--container", "cylinder:0.018,0.065"}, "none.csv"},
  };
  for (const auto& c : cases) {
    const auto out_dir = dir / "out";
    std::vector<std::string> args = c.args;
    // run takes a folder, analyze a report file inside one: either way nothing may appear.
    args.insert(args.end(),
                {"--out", c.args.front() == "analyze" ? (out_dir / "report.json").string()
                                                      : out_dir.string()});
    if (c.args.front() == "frobnicate") args = c.args;
    const auto result = run_beadpack(args);
    INFO(result.err);
    CHECK(result.exit_code == 2);
    CHECK_THAT(result.err, Contains(c.expect));
    CHECK_FALSE(std::filesystem::exists(out_dir));
  }
}
