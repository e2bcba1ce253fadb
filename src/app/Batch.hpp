// Copyright (c) 2026 the beadpack authors
// SPDX-License-Identifier: MIT
//
// What compare, sweep and regress share: reports as flat metric tables, a bounded pool of
// runs over std::thread, and statistics as JSON.
#pragma once

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <functional>
#include <map>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "packers/Packer.hpp"
#include "stats/Summary.hpp"

namespace beadpack::app {

/// Metric name → value of one run.
using Metrics = std::map<std::string, double>;

/// The metrics of one run: every numeric leaf of report.json under its dotted path
/// ("packing_fraction.sensor", "coordination.L-L.mean"), booleans as 0/1 ("network.L-L.spans"),
/// and, when `run` is given, those of run.json under "run." ("run.wall_s", "run.steps").
/// Arrays (profiles, histograms), strings and nulls are not metrics; neither are the seed
/// and the resolved scene. With `timing` false the machine-dependent figures of run.json
/// (keys ending in wall_s, cpu_s or _per_s: times and rates) are left out too, as regress wants.
Metrics run_metrics(const nlohmann::json& report, const nlohmann::json* run, bool timing = true);

/// One run of a batch.
struct BatchJob {
  const Scene* scene = nullptr;
  Method method = Method::Dem;
  std::uint64_t seed = 1;
  std::filesystem::path dir;  ///< run folder (packing.csv, run.json, report.json)
  std::size_t group = 0;      ///< jobs of one group are skipped together (one method)
  std::string label;          ///< names the run in progress lines ("dem seed-2")
  /// Reuse what an interrupted batch left in `dir` when it is this very run: see
  /// finished_run.
  bool resume = false;
  /// Not empty: a SIGINT or SIGTERM while the job packs leaves its state in
  /// dir/checkpoint.bin (app/RunCheckpoints.hpp), and the interrupt message names this
  /// command to continue; a job with `resume` then continues from that checkpoint when it is
  /// this very run's (method, seed, scene and build), bit for bit as if never stopped.
  std::string resume_command = {};
  /// With `resume_command`: also write the checkpoint every this many wall seconds (0: only
  /// on a signal), so that a run killed outright (SIGKILL, a lost machine) loses at most that.
  double checkpoint_every_s = 0.0;
  /// With `resume`: finished runs made by these other builds (git revisions, as run.json
  /// records them) are reused too: the user has checked (`cmp`) that they make the same
  /// packings, so a long study can move to a faster build without redoing its finished runs.
  std::vector<std::string> reuse_builds = {};
};

/// What became of one job.
struct BatchOutcome {
  enum class Status { Done, Skipped, Failed };
  Status status = Status::Skipped;
  std::string message;  ///< why it was skipped (InputError) or failed (RunError)
  Metrics metrics;
  double wall_s = 0.0;  ///< the method's own wall time (run.json wall_s)
};

/// What a finished run left in `job.dir`, when it is this job's run: run.json (written last,
/// so the folder is complete) names the same method, seed, build (git revision, or one of
/// `job.reuse_builds`) and resolved scene, and report.json parses. Empty otherwise (no folder, an
/// interrupted or another run), and the job runs again. A run is a pure function of those four, so
/// a reused run's metrics are the ones running it again would give.
std::optional<BatchOutcome> finished_run(const BatchJob& job);

/// Worker threads for `jobs` runs: min(hardware_concurrency, jobs, `limit` when > 0), >= 1.
unsigned batch_threads(std::size_t jobs, unsigned limit);

/// Runs every job on `threads` threads (each its own run_and_analyze into job.dir). Jobs are
/// taken in order; results are stored by job index, and every run is a pure function of
/// (scene, method, seed), so the outcomes do not depend on the thread count. An InputError
/// (a scene this method cannot run, e.g. dem with a z-periodic box) marks the job's whole
/// group as skipped: its later jobs are not started. A RunError fails that job only. With
/// several threads each run's OpenMP team is shrunk so that the machine is not
/// oversubscribed. Unless `quiet`, one line per finished run goes to stderr. A job with
/// `resume` whose run finished_run finds is not run again. `cores` (0: the machine's) is what
/// the runs may use together: an MPI rank's share when ranks share a machine.
std::vector<BatchOutcome> run_batch(const std::vector<BatchJob>& jobs, unsigned threads, bool quiet,
                                    unsigned cores = 0);

/// A comma-separated list of method names (compare's and sweep's --methods): each known and
/// listed once, at least one, in the order given (InputError naming the list otherwise).
std::vector<Method> parse_methods(const std::string& list);

/// compare's and sweep's --out, made ready before the first run: a folder that already holds
/// anything is refused (its stale run folders would be counted by regress later), unless
/// `overwrite`, which first removes the entries an earlier run of the command wrote there
/// (those for which `earlier` is true) and leaves every other file. Creates the folder and
/// returns whether it was there before (when not, a batch that produced nothing removes it).
bool prepare_batch_folder(const std::filesystem::path& out, bool overwrite,
                          const std::function<bool(const std::filesystem::path&)>& earlier,
                          const std::string& command);

/// A summary as JSON: n, mean, sd, se, ci95 [low, high], min, max, median (null when n = 0).
nlohmann::json summary_json(const stats::Summary& s);

/// A p-value as JSON: null when undefined.
nlohmann::json p_json(const std::optional<double>& p);

}  // namespace beadpack::app
