// Copyright (c) 2026 the beadpack authors
// SPDX-License-Identifier: MIT
//
// `sweep --shard I/N` and `merge`: shards are disjoint and cover the sweep, and their merged
// summaries are a serial sweep's, number for number, whether the shards shared one folder or
// ran apart.
#include <catch2/catch.hpp>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <set>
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

// 2 points x 2 seeds of deposition on the quick scene (seconds); no timing metric in the CSV,
// so a merged sweep.csv must equal the serial one byte for byte.
std::string sweep_text() { return quick_sweep_text("\"deposition\"", "deposition.trials", "1, 3"); }

int run(const std::vector<std::string>& args) {
  const auto r = run_beadpack(args);
  INFO(r.err);
  return r.exit_code;
}

}  // namespace

TEST_CASE("two shards merged give a serial sweep's summaries, and shards are disjoint and cover it",
          "[cli][sweep]") {
  TempDir dir;
  const auto sweep = dir / "s.toml";
  write_text(sweep, sweep_text());
  REQUIRE(run({"sweep", sweep.string(), "--out", (dir / "serial").string(), "--quiet"}) == 0);
  // Apart: two folders, merged into a third.
  REQUIRE(run({"sweep", sweep.string(), "--shard", "1/2", "--out", (dir / "a").string(),
               "--quiet"}) == 0);
  REQUIRE(run({"sweep", sweep.string(), "--shard", "2/2", "--out", (dir / "b").string(),
               "--quiet"}) == 0);
  CHECK_FALSE(fs::exists(dir / "a" / "sweep.json"));  // a shard writes no summary
  std::set<std::size_t> jobs;
  std::size_t listed = 0;
  for (const char* f : {"a/shard-1-of-2.json", "b/shard-2-of-2.json"}) {
    const auto m = read_json(dir / f);
    CHECK(m["jobs"] == 4);
    for (const auto& r : m["runs"]) {
      jobs.insert(r["job"].get<std::size_t>());
      ++listed;
      CHECK(r["status"] == "done");
    }
  }
  CHECK(listed == 4);       // disjoint ...
  CHECK(jobs.size() == 4);  // ... and covering
  REQUIRE(run({"merge", (dir / "a").string(), (dir / "b").string(), "--out",
               (dir / "merged").string(), "--quiet"}) == 0);
  const auto serial = read_json(dir / "serial" / "sweep.json");
  CHECK(without_timing(read_json(dir / "merged" / "sweep.json")) == without_timing(serial));
  CHECK(read_text(dir / "merged" / "sweep.csv") == read_text(dir / "serial" / "sweep.csv"));
  // Together: both shards in one folder (a batch array on a shared file system), merged there.
  for (const char* s : {"2/2", "1/2"}) {
    REQUIRE(run({"sweep", sweep.string(), "--shard", s, "--out", (dir / "shared").string(),
                 "--quiet"}) == 0);
  }
  REQUIRE(run({"merge", (dir / "shared").string(), "--quiet"}) == 0);
  CHECK(without_timing(read_json(dir / "shared" / "sweep.json")) == without_timing(serial));
}

TEST_CASE("a bad slice or an incomplete set of shards is refused with the reason", "[cli][sweep]") {
  TempDir dir;
  const auto sweep = dir / "s.toml";
  write_text(sweep, sweep_text());
  for (const char* bad : {"0/2", "3/2", "1/0", "a/b", "2", "-1/2", "1/2/3"}) {
    INFO(bad);
    const auto r = run_beadpack(
        {"sweep", sweep.string(), "--shard", bad, "--out", (dir / "x").string(), "--quiet"});
    CHECK(r.exit_code == 2);
    CHECK_THAT(r.err, Contains("--shard: '" + std::string(bad) + "' is not a slice"));
  }
  CHECK_FALSE(fs::exists(dir / "x"));  // refused before any folder is made
  REQUIRE(run({"sweep", sweep.string(), "--shard", "1/3", "--out", (dir / "p").string(),
               "--quiet"}) == 0);
  const auto missing = run_beadpack({"merge", (dir / "p").string()});
  CHECK(missing.exit_code == 2);
  CHECK_THAT(missing.err, Contains("shard(s) 2, 3 of 3 missing"));
  CHECK_FALSE(fs::exists(dir / "p" / "sweep.json"));
  const auto twice = run_beadpack({"merge", (dir / "p").string(), (dir / "p").string()});
  CHECK(twice.exit_code == 2);
  CHECK_THAT(twice.err, Contains("given twice"));
  const auto none = run_beadpack({"merge", dir.path().string()});
  CHECK(none.exit_code == 2);
  CHECK_THAT(none.err, Contains("holds no shard-I-of-N.json"));
}
