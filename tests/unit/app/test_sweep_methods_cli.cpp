// Copyright (c) 2026 the beadpack authors
// SPDX-License-Identifier: MIT
//
// `sweep --methods`: the fast methods of a study first, the rest later into the same --out
// with --resume; the finished study equals one sweep of every method.
#include <catch2/catch.hpp>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>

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

// One point, two methods, two seeds on the quick scene (seconds).
std::string sweep_text() {
  return quick_sweep_text("\"deposition\", \"ls\"", "deposition.trials", "2");
}

// The line of `text` holding `needle` (empty when none does).
std::string line_of(const std::string& text, const std::string& needle) {
  const auto at = text.find(needle);
  if (at == std::string::npos) return {};
  const auto begin = text.rfind('\n', at);
  const auto end = text.find('\n', at);
  return text.substr(begin == std::string::npos ? 0 : begin + 1,
                     end == std::string::npos ? std::string::npos
                                              : end - (begin == std::string::npos ? 0 : begin + 1));
}

}  // namespace

TEST_CASE("sweep --methods now and the rest with --resume give the whole sweep", "[cli][sweep]") {
  TempDir dir;
  const auto sweep = dir / "s.toml";
  write_text(sweep, sweep_text());
  REQUIRE(run_beadpack({"sweep", sweep.string(), "--out", (dir / "whole").string(), "--quiet"})
              .exit_code == 0);
  const auto part = run_beadpack(
      {"sweep", sweep.string(), "--methods", "deposition", "--out", (dir / "study").string()});
  INFO(part.err);
  REQUIRE(part.exit_code == 0);
  // Only deposition ran, and the summary says so.
  CHECK_FALSE(fs::exists(dir / "study" / "point-0" / "ls"));
  CHECK(read_json(dir / "study" / "sweep.json")["methods"] == nlohmann::json({"deposition"}));
  const auto rest =
      run_beadpack({"sweep", sweep.string(), "--resume", "--out", (dir / "study").string()});
  INFO(rest.err);
  REQUIRE(rest.exit_code == 0);
  // The deposition runs were kept, not run again.
  CHECK_THAT(rest.err, Contains("deposition seed-1 (seed"));
  CHECK_THAT(rest.err, Contains("finished earlier, reused"));
  CHECK(without_timing(read_json(dir / "study" / "sweep.json")) ==
        without_timing(read_json(dir / "whole" / "sweep.json")));
  CHECK(read_text(dir / "study" / "sweep.csv") == read_text(dir / "whole" / "sweep.csv"));
}

TEST_CASE("sweep --methods outside the file's methods, or with --shard, is refused",
          "[cli][sweep]") {
  TempDir dir;
  const auto sweep = dir / "s.toml";
  write_text(sweep, sweep_text());
  const auto other =
      run_beadpack({"sweep", sweep.string(), "--methods", "dem", "--out", (dir / "o").string()});
  CHECK(other.exit_code == 2);
  CHECK_THAT(other.err, Contains("'dem' is not one of"));
  CHECK_THAT(other.err, Contains("deposition, ls"));
  CHECK_FALSE(fs::exists(dir / "o"));
  const auto twice =
      run_beadpack({"sweep", sweep.string(), "--methods", "ls,ls", "--out", (dir / "t").string()});
  CHECK(twice.exit_code == 2);
  CHECK_THAT(twice.err, Contains("listed twice"));
  const auto sharded = run_beadpack({"sweep", sweep.string(), "--methods", "ls", "--shard", "1/2",
                                     "--out", (dir / "s").string()});
  CHECK(sharded.exit_code == 2);
  CHECK_THAT(sharded.err, Contains("not with --shard"));
}

TEST_CASE("sweep --resume redoes another build's finished run unless --reuse-build names it",
          "[cli][sweep]") {
  TempDir dir;
  const auto sweep = dir / "s.toml";
  write_text(sweep, sweep_text());
  const auto out = dir / "study";
  REQUIRE(run_beadpack({"sweep", sweep.string(), "--methods", "deposition", "--out", out.string(),
                        "--quiet"})
              .exit_code == 0);
  // Make seed-1's run look like another build's, as a run of an older binary does.
  const auto run_json = out / "point-0" / "deposition" / "seed-1" / "run.json";
  const auto as_other_build = [&] {
    nlohmann::json run = read_json(run_json);
    run["revision"] = "0123456789ab";
    write_text(run_json, run.dump(2) + "\n");
  };
  as_other_build();
  const auto redo = run_beadpack(
      {"sweep", sweep.string(), "--methods", "deposition", "--resume", "--out", out.string()});
  INFO(redo.err);
  REQUIRE(redo.exit_code == 0);
  // Seed 1 ran again (its run.json is this build's once more), seed 2 was reused.
  CHECK(read_json(run_json)["revision"] != "0123456789ab");
  CHECK_THAT(line_of(redo.err, "deposition seed-2 (seed"), Contains("finished earlier, reused"));
  CHECK_THAT(line_of(redo.err, "deposition seed-1 (seed"), !Contains("finished earlier, reused"));
  CHECK_FALSE(read_json(out / "sweep.json").contains("reused_builds"));

  as_other_build();
  const auto keep = run_beadpack({"sweep", sweep.string(), "--methods", "deposition", "--resume",
                                  "--reuse-build", "0123456789ab", "--out", out.string()});
  INFO(keep.err);
  REQUIRE(keep.exit_code == 0);
  // Both reused: the other build's run is kept as it is, and the summary names that build.
  CHECK(read_json(run_json)["revision"] == "0123456789ab");
  CHECK_THAT(line_of(keep.err, "deposition seed-1 (seed"), Contains("finished earlier, reused"));
  CHECK_THAT(line_of(keep.err, "deposition seed-2 (seed"), Contains("finished earlier, reused"));
  CHECK(read_json(out / "sweep.json")["reused_builds"] == nlohmann::json({"0123456789ab"}));

  // Without --resume there is nothing to reuse; a revision with a space is not one.
  const auto alone = run_beadpack({"sweep", sweep.string(), "--reuse-build", "0123456789ab",
                                   "--out", (dir / "alone").string()});
  CHECK(alone.exit_code == 2);
  CHECK_THAT(alone.err, Contains("--resume"));
  CHECK_FALSE(fs::exists(dir / "alone"));
  const auto spaced = run_beadpack(
      {"sweep", sweep.string(), "--resume", "--reuse-build", "01234 56789", "--out", out.string()});
  CHECK(spaced.exit_code == 2);
  CHECK_THAT(spaced.err, Contains("no spaces"));
  // Shards are merged by `beadpack merge`, which would not know the other build.
  const auto sharded = run_beadpack({"sweep", sweep.string(), "--resume", "--reuse-build",
                                     "0123456789ab", "--shard", "1/2", "--out", out.string()});
  CHECK(sharded.exit_code == 2);
  CHECK_THAT(sharded.err, Contains("--reuse-build"));
}
