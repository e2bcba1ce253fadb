// Copyright (c) 2026 the beadpack authors
// SPDX-License-Identifier: MIT
//
// `sweep --resume --partial`: the summaries of a sweep still running, from its finished runs
// only, without starting one; the sweep resumed later writes the whole summaries.
#include <catch2/catch.hpp>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <vector>

#include "support/Files.hpp"
#include "support/JsonFile.hpp"
#include "support/Process.hpp"
#include "support/SweepText.hpp"
#include "support/WithoutTiming.hpp"

using namespace beadpack::test;
using namespace beadpack::test::files;
using Catch::Matchers::Contains;
namespace fs = std::filesystem;

namespace {

// Two points, two methods, two seeds on the quick scene (seconds). Point 1's 100,000 beads
// overfill the 15 mm mould, so the sweep skips both methods there before any work.
std::string sweep_text() {
  return quick_sweep_text("\"deposition\", \"ls\"", "composition.count", "800, 100000");
}

// The cells of point 0's sweep.csv row of `method` (empty when there is none).
std::vector<std::string> csv_row(const std::string& csv, const std::string& method) {
  std::istringstream in(csv);
  for (std::string line; std::getline(in, line);) {
    if (!line.starts_with("0," + method + ",")) continue;
    std::vector<std::string> cells;
    std::istringstream row(line);
    for (std::string cell; std::getline(row, cell, ',');) cells.push_back(cell);
    return cells;
  }
  return {};
}

// The index of sweep.csv's header column `name` (npos when there is none).
std::size_t csv_column(const std::string& csv, const std::string& name) {
  std::istringstream header(csv.substr(0, csv.find('\n')));
  std::size_t k = 0;
  for (std::string cell; std::getline(header, cell, ','); ++k) {
    if (cell == name) return k;
  }
  return std::string::npos;
}

}  // namespace

TEST_CASE("sweep --partial summarises the finished runs and starts none", "[cli][sweep]") {
  TempDir dir;
  const auto sweep = dir / "s.toml";
  write_text(sweep, sweep_text());
  const auto whole = dir / "whole";
  REQUIRE(run_beadpack({"sweep", sweep.string(), "--out", whole.string(), "--quiet"}).exit_code ==
          0);
  const nlohmann::json full = read_json(whole / "sweep.json");
  const auto skip_of = [](const nlohmann::json& j, const char* method) {
    return j["points"][1]["methods"][method]["skipped"];
  };
  REQUIRE(skip_of(full, "ls").is_string());  // the overfull point, skipped by the sweep
  // A study half done: both deposition runs and LS seed 1 finished; LS seed 2 was stopped
  // while it packed (its folder holds no run.json, the last file a run writes).
  const auto study = dir / "study";
  fs::copy(whole, study, fs::copy_options::recursive);
  fs::remove(study / "sweep.json");
  fs::remove(study / "sweep.csv");
  const auto in_flight = study / "point-0" / "ls" / "seed-2";
  fs::remove(in_flight / "run.json");

  const auto partial =
      run_beadpack({"sweep", sweep.string(), "--resume", "--partial", "--out", study.string()});
  INFO(partial.err);
  REQUIRE(partial.exit_code == 0);
  CHECK_THAT(partial.err, Contains("3 run(s) of 8 (partial summary: 1 still pending)"));
  // No run was started: the stopped one is still without its run.json.
  CHECK_FALSE(fs::exists(in_flight / "run.json"));
  const nlohmann::json part = read_json(study / "sweep.json");
  CHECK(part["partial"] == true);
  CHECK(part["runs_finished"] == 3);
  CHECK(part["runs_pending"] == 1);
  const nlohmann::json& ls = part["points"][0]["methods"]["ls"];
  CHECK(ls["runs"] == 1);
  CHECK(ls["pending"] == 1);
  CHECK(ls["metrics"]["packing_fraction.sensor"]["n"] == 1);
  // The skipped point is skipped with the sweep's own reason, not pending.
  for (const char* method : {"deposition", "ls"}) {
    CHECK(part["points"][1]["methods"][method]["pending"] == 0);
    CHECK(skip_of(part, method) == skip_of(full, method));
  }
  // A (point, method) whose runs have all finished has the whole sweep's summary.
  CHECK(without_timing(part["points"][0]["methods"]["deposition"]["metrics"]) ==
        without_timing(full["points"][0]["methods"]["deposition"]["metrics"]));
  CHECK(part["points"][0]["methods"]["deposition"]["pending"] == 0);
  const std::string csv = read_text(study / "sweep.csv");
  CHECK(csv_row(csv, "deposition") == csv_row(read_text(whole / "sweep.csv"), "deposition"));
  const std::size_t runs = csv_column(csv, "runs");
  REQUIRE(runs != std::string::npos);
  const std::vector<std::string> ls_row = csv_row(csv, "ls");
  REQUIRE(ls_row.size() > runs);
  CHECK(ls_row[runs] == "1");  // one of LS's two seeds has finished

  // Resumed, the sweep runs the pending run and writes the whole sweep's summaries, with no
  // trace of the partial ones.
  const auto rest = run_beadpack({"sweep", sweep.string(), "--resume", "--out", study.string()});
  INFO(rest.err);
  REQUIRE(rest.exit_code == 0);
  CHECK(fs::exists(in_flight / "run.json"));
  const nlohmann::json done = read_json(study / "sweep.json");
  CHECK_FALSE(done.contains("partial"));
  CHECK(without_timing(done) == without_timing(full));
  CHECK(read_text(study / "sweep.csv") == read_text(whole / "sweep.csv"));

  // With nothing pending, --partial would only replace the whole summaries: refused, and
  // they are left as they are.
  const std::string summary = read_text(study / "sweep.json");
  const auto again =
      run_beadpack({"sweep", sweep.string(), "--resume", "--partial", "--out", study.string()});
  CHECK(again.exit_code == 2);
  CHECK_THAT(again.err, Contains("is pending"));
  CHECK(read_text(study / "sweep.json") == summary);
}

TEST_CASE("sweep --partial with nothing finished, without --resume or with --shard is refused",
          "[cli][sweep]") {
  TempDir dir;
  const auto sweep = dir / "s.toml";
  write_text(sweep, sweep_text());
  // No such folder: --partial makes none (a sweep about to start there must not lose it).
  const auto missing = run_beadpack(
      {"sweep", sweep.string(), "--resume", "--partial", "--out", (dir / "missing").string()});
  CHECK(missing.exit_code == 2);
  CHECK_THAT(missing.err, Contains("no such folder"));
  CHECK_FALSE(fs::exists(dir / "missing"));
  // Nothing has finished (a sweep just started): exit 2, nothing written, the folder kept.
  const auto started = dir / "started" / "point-0" / "ls" / "seed-1";
  fs::create_directories(started);
  const auto none = run_beadpack(
      {"sweep", sweep.string(), "--resume", "--partial", "--out", (dir / "started").string()});
  CHECK(none.exit_code == 2);
  CHECK_THAT(none.err, Contains("no run of the sweep has finished"));
  CHECK_THAT(none.err, Contains("4 of 8 pending"));  // point 1's four runs are skipped
  CHECK(fs::exists(started));
  CHECK_FALSE(fs::exists(dir / "started" / "sweep.json"));
  // --partial reads what --resume would reuse; a shard's runs are summarised by merge.
  const auto alone =
      run_beadpack({"sweep", sweep.string(), "--partial", "--out", (dir / "alone").string()});
  CHECK(alone.exit_code == 2);
  CHECK_THAT(alone.err, Contains("--resume"));
  CHECK_FALSE(fs::exists(dir / "alone"));
  const auto sharded = run_beadpack({"sweep", sweep.string(), "--resume", "--partial", "--shard",
                                     "1/2", "--out", (dir / "started").string()});
  CHECK(sharded.exit_code == 2);
  CHECK_THAT(sharded.err, Contains("--shard"));
  CHECK_FALSE(fs::exists(dir / "started" / "sweep.json"));
}
