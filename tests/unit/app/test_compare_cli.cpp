// Copyright (c) 2026 the beadpack authors
// SPDX-License-Identifier: MIT
//
// `beadpack compare` and `beadpack sweep` end to end: a tiny periodic box (deposition and
// ls finish in seconds; dem is skipped because the scene has no [material]) and
// experiments/scenes/quick.toml. The box holds 500 beads: ls needs a periodic box at least
// four neighborhoods of the largest bead wide (Ls.cpp), which 300 no longer give.
#include <catch2/catch.hpp>
#include <cstdint>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "stats/Compare.hpp"
#include "stats/HypothesisTests.hpp"
#include "support/Files.hpp"
#include "support/JsonFile.hpp"
#include "support/Process.hpp"
#include "support/Tolerances.hpp"

using namespace beadpack;
using namespace beadpack::test;
using beadpack::test::files::read_json;
using Catch::Matchers::Contains;
using Catch::Matchers::WithinRel;

namespace {

const std::string tiny_box = R"(name = "tiny-box"
[container]
shape = "box"
size = [0.008, 0.008, 0.03]
periodic = [true, true, false]
[[species]]
name = "L"
density = 1660.0
diameter = { distribution = "uniform", min = 2.0e-3, max = 2.5e-3 }
[[species]]
name = "S"
density = 1660.0
diameter = { distribution = "uniform", min = 0.6e-3, max = 0.9e-3 }
[composition]
volume_fractions = { L = 0.8, S = 0.2 }
count = 500
[ls]
boundary = "periodic"
[analysis]
sensor_inset = { wall = 0.5, base = 1.0, top = 1.0 }
)";

bool ends_with(const std::string& s, const std::string& tail) {
  return s.size() >= tail.size() && s.compare(s.size() - tail.size(), tail.size(), tail) == 0;
}

// run.json's times and rates depend on the machine's load (Batch.hpp's rule).
bool is_timing(const std::string& metric) {
  return metric.starts_with("run.") &&
         (ends_with(metric, "wall_s") || ends_with(metric, "cpu_s") || ends_with(metric, "_per_s"));
}

}  // namespace

TEST_CASE("compare: runs, skips, statistics, and independence of the thread count",
          "[app][compare]") {
  files::TempDir dir;
  const auto scene = dir / "tiny.toml";
  files::write_text(scene, tiny_box);
  const auto out2 = dir / "two";
  const auto r2 = run_beadpack({"compare", scene.string(), "--methods", "dem,deposition,ls",
                                "--seeds", "3", "--out", out2.string(), "--threads", "2"});
  INFO(r2.out << r2.err);
  REQUIRE(r2.exit_code == 0);
  // dem cannot run this scene: skipped with the reason, not a failure.
  CHECK_THAT(r2.err, Contains("skipping dem"));
  CHECK_THAT(r2.err, Contains("[material]"));
  CHECK_THAT(r2.err, Contains("[6/9]"));  // one progress line per finished run

  const auto c = read_json(out2 / "compare.json");
  CHECK(c["reference"] == "deposition");  // no dem: the first method that ran
  REQUIRE(c["methods"].size() == 3);
  CHECK(c["methods"][0]["name"] == "dem");
  CHECK_FALSE(c["methods"][0]["skipped"].is_null());
  CHECK(c["methods"][1]["runs"] == 3);
  CHECK(c["methods"][2]["runs"] == 3);
  // Seeds: the k-th derived from base seed 1, the same for every method, written in run.json.
  for (std::size_t k = 1; k <= 3; ++k) {
    const std::uint64_t seed = stats::derived_seed(1, k);
    CHECK(c["seeds"][k - 1] == seed);
    for (const char* method : {"deposition", "ls"}) {
      const auto run_dir = out2 / method / ("seed-" + std::to_string(k));
      CHECK(read_json(run_dir / "run.json")["seed"] == seed);
      CHECK(std::filesystem::exists(run_dir / "report.json"));
      CHECK(std::filesystem::exists(run_dir / "packing.csv"));
    }
  }
  // The statistics recomputed from the run folders' reports.
  std::vector<double> dep, ls;
  for (int k = 1; k <= 3; ++k) {
    const auto seed = "seed-" + std::to_string(k);
    dep.push_back(
        read_json(out2 / "deposition" / seed / "report.json")["packing_fraction"]["sensor"]);
    ls.push_back(read_json(out2 / "ls" / seed / "report.json")["packing_fraction"]["sensor"]);
  }
  const auto& phi = c["metrics"]["packing_fraction.sensor"];
  const double dep_mean = (dep[0] + dep[1] + dep[2]) / 3;
  const double ls_mean = (ls[0] + ls[1] + ls[2]) / 3;
  CHECK_THAT(phi["deposition"]["mean"].get<double>(), WithinRel(dep_mean, tol::round_off));
  CHECK_THAT(phi["ls"]["difference"].get<double>(), WithinRel(ls_mean - dep_mean, tol::two_paths));
  CHECK_THAT(phi["ls"]["welch_p"].get<double>(),
             WithinRel(stats::welch_test(ls, dep).p, tol::round_off));
  CHECK_THAT(phi["ls"]["ks_p"].get<double>(), WithinRel(stats::ks_test(ls, dep).p, tol::round_off));
  CHECK_FALSE(phi.contains("dem"));
  CHECK(c["metrics"].contains("network.L-L.spans"));
  CHECK(c["methods"][1]["wall_s"]["n"] == 3);
  const std::string md = files::read_text(out2 / "compare.md");
  CHECK_THAT(md, Contains("| packing_fraction.sensor |"));
  CHECK_THAT(md, Contains("ls − deposition"));
  CHECK_THAT(md, Contains("dem skipped"));

  // One thread: the same numbers, but for the wall-clock figures.
  const auto out1 = dir / "one";
  const auto r1 = run_beadpack({"compare", scene.string(), "--methods", "deposition,ls", "--seeds",
                                "3", "--out", out1.string(), "--threads", "1", "--quiet"});
  REQUIRE(r1.exit_code == 0);
  CHECK(r1.err.empty());
  const auto c1 = read_json(out1 / "compare.json");
  std::size_t compared = 0;
  for (const auto& [metric, value] : c["metrics"].items()) {
    if (is_timing(metric)) continue;
    INFO(metric);
    CHECK(c1["metrics"][metric] == value);
    ++compared;
  }
  CHECK(compared > 50);

  // The two sets are the same runs: regress passes one against the other's reference.
  const auto ref = dir / "REF.json";
  REQUIRE(run_beadpack({"regress", out2.string(), "--reference", ref.string(), "--write-reference"})
              .exit_code == 0);
  const auto reg = run_beadpack({"regress", out1.string(), "--reference", ref.string()});
  INFO(reg.out << reg.err);
  CHECK(reg.exit_code == 0);
}

TEST_CASE("compare: bad input exits 2", "[app][compare]") {
  files::TempDir dir;
  const auto scene = dir / "tiny.toml";
  files::write_text(scene, tiny_box);
  const auto unknown = run_beadpack(
      {"compare", scene.string(), "--methods", "deposition,foo", "--out", (dir / "x").string()});
  CHECK(unknown.exit_code == 2);
  CHECK_THAT(unknown.err, Contains("foo"));
  const auto twice = run_beadpack(
      {"compare", scene.string(), "--methods", "ls,ls", "--out", (dir / "x").string()});
  CHECK(twice.exit_code == 2);
  const auto only_dem =
      run_beadpack({"compare", scene.string(), "--methods", "dem", "--out", (dir / "x").string()});
  CHECK(only_dem.exit_code == 2);  // nothing could run
  CHECK_THAT(only_dem.err, Contains("no method produced a run"));
}

TEST_CASE("sweep: a grid over the small-bead fraction", "[app][compare][sweep]") {
  files::TempDir dir;
  files::write_text(dir / "tiny.toml", tiny_box);
  files::write_text(dir / "sweep.toml", R"(name = "tiny-percolation"
scene = "tiny.toml"
methods = ["deposition"]
seeds = 2
set = ["composition.count=500"]
metrics = ["network.L-L.spans", "network.L-L.largest_fraction", "packing_fraction.sensor"]
[[parameter]]
key = "composition.volume_fractions"
values = [{ L = 0.9, S = 0.1 }, { L = 0.6, S = 0.4 }]
)");
  const auto out = dir / "out";
  const auto r = run_beadpack({"sweep", (dir / "sweep.toml").string(), "--out", out.string()});
  INFO(r.out << r.err);
  REQUIRE(r.exit_code == 0);
  const std::string csv = files::read_text(out / "sweep.csv");
  CHECK_THAT(
      csv,
      Contains("point,method,composition.volume_fractions.L,composition.volume_fractions.S,runs,"
               "network.L-L.spans.mean,network.L-L.spans.sd,"));
  CHECK_THAT(csv, Contains("\n0,deposition,0.9,0.1,2,"));
  CHECK_THAT(csv, Contains("\n1,deposition,0.6,0.4,2,"));
  const auto j = read_json(out / "sweep.json");
  REQUIRE(j["points"].size() == 2);
  // Each point's scene is the override applied: the S fraction of point 1 is 0.4.
  CHECK(j["points"][1]["overrides"][0] == "composition.count=500");
  // The value's text as the sweep file writes it (scene/SweepFile.cpp, source_text).
  CHECK(j["points"][1]["overrides"][1] == "composition.volume_fractions={ L = 0.6, S = 0.4 }");
  CHECK(j["points"][1]["scene"]["composition"]["count"] == 500);
  // The point's mean is the mean over its run folders.
  double sum = 0.0;
  for (int k = 1; k <= 2; ++k) {
    sum += read_json(out / "point-1" / "deposition" / ("seed-" + std::to_string(k)) /
                     "report.json")["packing_fraction"]["sensor"]
               .get<double>();
  }
  const auto& m = j["points"][1]["methods"]["deposition"]["metrics"]["packing_fraction.sensor"];
  CHECK_THAT(m["mean"].get<double>(), WithinRel(sum / 2, tol::round_off));
  CHECK(m["n"] == 2);
}

TEST_CASE("compare on experiments/scenes/quick.toml with the fast packers", "[app][compare]") {
  files::TempDir dir;
  const std::string quick = std::string(BEADPACK_SOURCE_DIR) + "/experiments/scenes/quick.toml";
  const auto out = dir / "quick";
  const auto r = run_beadpack(
      {"compare", quick, "--methods", "deposition,ls", "--seeds", "2", "--out", out.string()});
  INFO(r.out << r.err);
  // A failed run (exit 1) is listed, not fatal; bad input (exit 2) would be a bug here.
  REQUIRE((r.exit_code == 0 || r.exit_code == 1));
  const auto c = read_json(out / "compare.json");
  std::size_t runs = 0, failed = 0;
  for (const auto& m : c["methods"]) {
    CHECK(m["skipped"].is_null());
    runs += m["runs"].get<std::size_t>();
    failed += m["failed"].size();
  }
  CHECK(runs + failed == 4);
  CHECK(runs >= 1);
  CHECK(r.exit_code == (failed > 0 ? 1 : 0));
  CHECK(c["metrics"].contains("packing_fraction.sensor"));
  CHECK(std::filesystem::exists(out / "compare.md"));
}

TEST_CASE("sweep --resume: the runs an interrupted sweep finished are reused, the rest redone",
          "[app][compare][sweep]") {
  files::TempDir dir;
  files::write_text(dir / "tiny.toml", tiny_box);
  files::write_text(dir / "sweep.toml", R"(scene = "tiny.toml"
methods = ["deposition"]
seeds = 2
metrics = ["packing_fraction.sensor", "coordination.all.mean"]
[[parameter]]
key = "composition.volume_fractions"
values = [{ L = 0.9, S = 0.1 }, { L = 0.6, S = 0.4 }]
)");
  const auto out = dir / "out";
  const auto first = run_beadpack({"sweep", (dir / "sweep.toml").string(), "--out", out.string()});
  INFO(first.out << first.err);
  REQUIRE(first.exit_code == 0);
  const auto kept = out / "point-0" / "deposition" / "seed-1";
  const auto cut = out / "point-1" / "deposition" / "seed-2";
  const std::string kept_packing = files::read_text(kept / "packing.csv");
  const std::string cut_packing = files::read_text(cut / "packing.csv");
  const std::string first_csv = files::read_text(out / "sweep.csv");
  // An interruption: one run stopped before its run.json (the last file a run writes), one
  // left a run.json of another seed (a folder of some other sweep); the summaries are gone.
  std::filesystem::remove(cut / "run.json");
  auto other = read_json(out / "point-1" / "deposition" / "seed-1" / "run.json");
  other["seed"] = other["seed"].get<std::uint64_t>() + 1;
  files::write_text(out / "point-1" / "deposition" / "seed-1" / "run.json", other.dump(2));
  std::filesystem::remove(out / "sweep.json");
  std::filesystem::remove(out / "sweep.csv");
  const auto again =
      run_beadpack({"sweep", (dir / "sweep.toml").string(), "--out", out.string(), "--resume"});
  INFO(again.out << again.err);
  REQUIRE(again.exit_code == 0);
  // Two runs reused (their lines say so), two redone.
  std::size_t reused = 0;
  for (std::size_t at = again.err.find("reused from"); at != std::string::npos;
       at = again.err.find("reused from", at + 1))
    ++reused;
  CHECK(reused == 2);
  CHECK_THAT(again.err, Contains("point-0 deposition seed-1 (seed"));
  // The redone run is the same packing, bit for bit; the reused one was not touched.
  CHECK(files::read_text(cut / "packing.csv") == cut_packing);
  CHECK(files::read_text(kept / "packing.csv") == kept_packing);
  CHECK(read_json(out / "point-1" / "deposition" / "seed-1" / "run.json")["seed"] != other["seed"]);
  // The summaries are the uninterrupted sweep's: every metric column of sweep.csv agrees
  // (no timing metric was asked for, so the whole file is the same).
  CHECK(files::read_text(out / "sweep.csv") == first_csv);
}
