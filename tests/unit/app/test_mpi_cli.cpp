// Copyright (c) 2026 the beadpack authors
// SPDX-License-Identifier: MIT
//
// The MPI build only (BEADPACK_MPI found or ON): `mpiexec -n 2 beadpack sweep|compare` writes
// the serial command's summaries, the times and rates aside.
#include <catch2/catch.hpp>

#if BEADPACK_MPI
#include <sys/wait.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>
#include <utility>

#include "support/Files.hpp"
#include "support/Process.hpp"
#include "support/WithoutTiming.hpp"

using namespace beadpack::test;
using namespace beadpack::test::files;

namespace {

// `beadpack ARGS` under `mpiexec -n 2`; its exit status (as std::system gives it) and output.
std::pair<int, std::string> run_on_two_ranks(const std::string& args, const TempDir& dir) {
  // OpenMPI refuses root unless told; --oversubscribe: the test machine may have fewer cores.
  // Under ./scripts/test --sanitize the ranks check no leaks: OpenMPI's MPI_Finalize leaves
  // its tables allocated in plugins it has unloaded, which LeakSanitizer cannot name (so no
  // suppression can match them). Every other test checks beadpack's own code for leaks.
  const char* asan = std::getenv("ASAN_OPTIONS");
  const std::string no_leak_check =
      "ASAN_OPTIONS='" + std::string(asan ? asan : "") + (asan ? ":" : "") + "detect_leaks=0' ";
  const std::string cmd =
      no_leak_check + "OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 '" +
      std::string(BEADPACK_MPIEXEC) + "' -n 2 --oversubscribe '" + std::string(BEADPACK_BINARY) +
      "' " + args + " > '" + (dir / "mpi.log").string() + "' 2>&1";
  const int status = std::system(cmd.c_str());
  return {status, read_text(dir / "mpi.log")};
}

}  // namespace

TEST_CASE("mpiexec -n 2 beadpack sweep gives the serial sweep's summaries", "[cli][mpi]") {
  TempDir dir;
  const auto sweep = dir / "s.toml";
  write_text(sweep, "scene = \"" + std::string(BEADPACK_SOURCE_DIR) +
                        "/experiments/scenes/quick.toml\"\nmethods = [\"deposition\"]\nseeds = 2\n"
                        "metrics = [\"packing_fraction.sensor\"]\n[[parameter]]\n"
                        "key = \"deposition.trials\"\nvalues = [1, 3]\n");
  REQUIRE(run_beadpack({"sweep", sweep.string(), "--out", (dir / "serial").string(), "--quiet"})
              .exit_code == 0);
  const auto [status, log] = run_on_two_ranks(
      "sweep '" + sweep.string() + "' --out '" + (dir / "mpi").string() + "' --quiet", dir);
  INFO(log);
  REQUIRE(status == 0);
  std::ifstream a(dir / "serial" / "sweep.json");
  std::ifstream b(dir / "mpi" / "sweep.json");
  CHECK(without_timing(nlohmann::json::parse(b)) == without_timing(nlohmann::json::parse(a)));
  CHECK(read_text(dir / "mpi" / "sweep.csv") == read_text(dir / "serial" / "sweep.csv"));
  // Each rank ran its shard: both records are there.
  CHECK(std::filesystem::exists(dir / "mpi" / "shard-1-of-2.json"));
  CHECK(std::filesystem::exists(dir / "mpi" / "shard-2-of-2.json"));
}

TEST_CASE("mpiexec -n 2 beadpack compare gives the serial comparison", "[cli][mpi]") {
  TempDir dir;
  const std::string scene = std::string(BEADPACK_SOURCE_DIR) + "/experiments/scenes/quick.toml";
  // Two methods of three seeds: six runs, so each rank holds runs of both methods.
  const std::string common = " --methods deposition,ls --seeds 3";
  REQUIRE(run_beadpack({"compare", scene, "--methods", "deposition,ls", "--seeds", "3", "--out",
                        (dir / "serial").string(), "--quiet"})
              .exit_code == 0);
  const auto [status, log] = run_on_two_ranks(
      "compare '" + scene + "'" + common + " --out '" + (dir / "mpi").string() + "'", dir);
  INFO(log);
  REQUIRE(status == 0);
  // The runs were split, not each rank running all six (which would also match).
  CHECK_THAT(log, Catch::Matchers::Contains("6 run(s) over 2 MPI ranks"));
  std::ifstream a(dir / "serial" / "compare.json");
  std::ifstream b(dir / "mpi" / "compare.json");
  CHECK(without_timing(nlohmann::json::parse(b)) == without_timing(nlohmann::json::parse(a)));
  // The packings themselves, not only their statistics: rank 1 ran seed 2 of deposition.
  CHECK(read_text(dir / "mpi" / "deposition" / "seed-2" / "packing.csv") ==
        read_text(dir / "serial" / "deposition" / "seed-2" / "packing.csv"));
  // The ranks' records are gone once rank 0 has read them.
  for (const auto& entry : std::filesystem::directory_iterator(dir / "mpi"))
    CHECK(entry.path().filename().string().rfind(".compare-rank-", 0) != 0);
}

TEST_CASE("mpiexec -n 2 beadpack compare into a used folder is refused on every rank",
          "[cli][mpi]") {
  TempDir dir;
  std::filesystem::create_directories(dir / "used");
  write_text(dir / "used" / "notes.txt", "mine\n");
  const auto [status, log] = run_on_two_ranks(
      "compare '" + std::string(BEADPACK_SOURCE_DIR) +
          "/experiments/scenes/quick.toml' --methods deposition --seeds 2 --out '" +
          (dir / "used").string() + "' --quiet",
      dir);
  // Exit 2 from every rank (mpiexec reports the first non-zero one), one message, no hang.
  CHECK(WIFEXITED(status));
  CHECK(WEXITSTATUS(status) == 2);
  CHECK_THAT(log, Catch::Matchers::Contains("--overwrite"));
  CHECK(read_text(dir / "used" / "notes.txt") == "mine\n");
}
#endif
