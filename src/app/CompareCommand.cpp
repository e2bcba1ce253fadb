// Copyright (c) 2026 the beadpack authors
// SPDX-License-Identifier: MIT
//
// beadpack compare SCENE --methods dem,deposition,ls --seeds K --out DIR
// Runs every method K times (seed k = stats::derived_seed(--seed, k), k = 1..K, the same
// seeds for every method) into DIR/<method>/seed-<k>/, then writes DIR/compare.json and
// DIR/compare.md: per metric, mean ± sd per method and each method's difference from dem
// (or the first method when dem is absent) with Welch and KS p-values; wall time per method.
#include <algorithm>
#include <fstream>
#include <iostream>
#include <memory>
#include <optional>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "app/Batch.hpp"
#include "app/Commands.hpp"
#include "app/ExitCodes.hpp"
#include "app/Mpi.hpp"
#include "core/Errors.hpp"
#include "core/Version.hpp"
#include "io/AtomicFile.hpp"
#include "scene/SceneFile.hpp"
#include "scene/SceneJson.hpp"
#include "stats/Compare.hpp"

namespace beadpack::app {

namespace {

struct CompareArgs {
  std::string scene;
  std::string methods = names_of(beadpack::methods, ",");
  int seeds = 5;
  std::uint64_t seed = 1;
  std::string out = "compare";
  std::vector<std::string> overrides;
  unsigned threads = 0;
  bool quiet = false;
  bool overwrite = false;
};

// The record a rank leaves of its runs that did not finish (a finished run's folder says the
// rest): rank 0 reads every rank's once all are done.
std::filesystem::path rank_record(const std::filesystem::path& out, const MpiWorld& world) {
  return out / (".compare-rank-" + std::to_string(world.rank + 1) + "-of-" +
                std::to_string(world.size) + ".json");
}

// Under mpirun rank r runs the jobs j with j mod K = r, each rank on its share of the
// machine's cores, and rank 0 gathers what became of every job; every run is a pure function
// of its scene, method, seed and build, so the outcomes are a serial run's. Other ranks get
// nothing back.
std::optional<std::vector<BatchOutcome>> run_on_ranks(const std::vector<BatchJob>& jobs,
                                                      const CompareArgs& args,
                                                      const std::filesystem::path& out) {
  const MpiWorld world = mpi_world();
  std::vector<std::size_t> mine;
  for (std::size_t j = static_cast<std::size_t>(world.rank); j < jobs.size();
       j += static_cast<std::size_t>(world.size))
    mine.push_back(j);
  std::vector<BatchJob> slice;
  for (const std::size_t j : mine) slice.push_back(jobs[j]);
  const unsigned cores =
      std::max(1u, std::thread::hardware_concurrency() / static_cast<unsigned>(world.local_size));
  const unsigned threads = batch_threads(slice.size(), args.threads > 0 ? args.threads : cores);
  if (!args.quiet && world.rank == 0) {
    std::cerr << "compare " << args.scene << ": " << jobs.size() << " run(s) over " << world.size
              << " MPI ranks, " << threads << " at once on each\n";
  }
  const std::vector<BatchOutcome> done =
      run_batch(slice, threads, args.quiet || world.rank > 0, cores);
  nlohmann::json record = nlohmann::json::array();
  for (std::size_t k = 0; k < mine.size(); ++k) {
    if (done[k].status == BatchOutcome::Status::Done) continue;
    record.push_back(
        {{"job", mine[k]},
         {"status", done[k].status == BatchOutcome::Status::Failed ? "failed" : "skipped"},
         {"message", done[k].message}});
  }
  write_file_atomic(rank_record(out, world), record.dump() + "\n");
  mpi_barrier();  // every rank's runs and record are on disk
  if (world.rank != 0) return std::nullopt;

  std::vector<BatchOutcome> outcomes(jobs.size());
  std::vector<bool> known(jobs.size(), false);
  for (int r = 0; r < world.size; ++r) {
    const auto file = rank_record(out, {r, world.size, world.local_size});
    std::ifstream in(file);
    for (const auto& entry : nlohmann::json::parse(in)) {
      const auto j = entry["job"].get<std::size_t>();
      outcomes[j].status = entry["status"] == "failed" ? BatchOutcome::Status::Failed
                                                       : BatchOutcome::Status::Skipped;
      outcomes[j].message = entry["message"].get<std::string>();
      known[j] = true;
    }
    in.close();
    std::filesystem::remove(file);
  }
  for (std::size_t j = 0; j < jobs.size(); ++j) {
    if (known[j]) continue;
    auto finished = finished_run(jobs[j]);
    if (!finished)
      throw RunError(jobs[j].dir.string() + ": its rank reported the run done, but its folder " +
                     "holds no finished run of this build (is --out on a file system every " +
                     "rank sees?)");
    outcomes[j] = std::move(*finished);
  }
  return outcomes;
}

int summarize(const CompareArgs& args, const Scene& scene, const std::vector<Method>& methods,
              const std::vector<std::uint64_t>& seeds, const std::vector<BatchJob>& jobs,
              const std::vector<BatchOutcome>& outcomes, bool existed);

int compare_command(const CompareArgs& args) {
  const Scene scene = load_scene(args.scene, args.overrides);
  const std::vector<Method> methods = parse_methods(args.methods);
  const std::filesystem::path out(args.out);
  // What an earlier compare wrote: its two files and a folder per method.
  const auto earlier = [](const std::filesystem::path& name) {
    if (name == "compare.json" || name == "compare.md") return true;
    for (const auto& [method, method_text] : beadpack::methods)
      if (name == method_text) return true;
    return false;
  };
  const MpiWorld world = mpi_world();
  bool existed = false;
  if (world.size == 1) {
    existed = prepare_batch_folder(out, args.overwrite, earlier, "compare");
  } else {
    // Rank 0 makes the folder ready; its refusal is every rank's exit code.
    int code = 0;
    if (world.rank == 0) {
      code = exit_code_of([&] {
        existed = prepare_batch_folder(out, args.overwrite, earlier, "compare");
        return 0;
      });
    }
    if (const int worst = mpi_max(code); worst != 0) return worst;
  }

  std::vector<std::uint64_t> seeds;
  for (int k = 1; k <= args.seeds; ++k)
    seeds.push_back(stats::derived_seed(args.seed, static_cast<std::size_t>(k)));
  std::vector<BatchJob> jobs;
  for (std::size_t m = 0; m < methods.size(); ++m) {
    const std::string name(method_name(methods[m]));
    for (std::size_t k = 0; k < seeds.size(); ++k) {
      const std::string folder = "seed-" + std::to_string(k + 1);
      jobs.push_back({&scene, methods[m], seeds[k], out / name / folder, m, name + " " + folder});
    }
  }
  if (world.size > 1) {
    int code = 0;
    const auto outcomes = run_on_ranks(jobs, args, out);
    // Rank 0's summary may fail too: the other ranks wait for its code in mpi_max.
    if (outcomes) {
      code = exit_code_of(
          [&] { return summarize(args, scene, methods, seeds, jobs, *outcomes, existed); });
    }
    return mpi_max(code);
  }
  const unsigned threads = batch_threads(jobs.size(), args.threads);
  if (!args.quiet) {
    std::cerr << "compare " << scene.name << ": " << methods.size() << " method(s) x "
              << seeds.size() << " seed(s) on " << threads << " thread(s)\n";
  }
  return summarize(args, scene, methods, seeds, jobs, run_batch(jobs, threads, args.quiet),
                   existed);
}

// compare.json and compare.md from every job's outcome.
int summarize(const CompareArgs& args, const Scene& scene, const std::vector<Method>& methods,
              const std::vector<std::uint64_t>& seeds, const std::vector<BatchJob>& jobs,
              const std::vector<BatchOutcome>& outcomes, bool existed) {
  const std::filesystem::path out(args.out);
  // Gather per method; a skipped method leaves the comparison with its reason.
  std::vector<stats::MethodSamples> samples;
  nlohmann::json method_json = nlohmann::json::array();
  std::size_t failed_runs = 0;
  for (std::size_t m = 0; m < methods.size(); ++m) {
    const std::string name(method_name(methods[m]));
    stats::MethodSamples s;
    s.method = name;
    nlohmann::json failed = nlohmann::json::array();
    std::string skipped;
    for (std::size_t i = 0; i < jobs.size(); ++i) {
      if (jobs[i].group != m) continue;
      const auto& o = outcomes[i];
      if (o.status == BatchOutcome::Status::Skipped) {
        skipped = o.message;
      } else if (o.status == BatchOutcome::Status::Failed) {
        failed.push_back(
            {{"seed", jobs[i].seed}, {"dir", jobs[i].dir.string()}, {"message", o.message}});
        ++failed_runs;
      } else {
        s.wall_s.push_back(o.wall_s);
        for (const auto& [metric, value] : o.metrics) s.metrics[metric].push_back(value);
      }
    }
    nlohmann::json mj = {{"name", name}, {"runs", s.wall_s.size()}, {"failed", failed}};
    mj["skipped"] = skipped.empty() ? nlohmann::json(nullptr) : nlohmann::json(skipped);
    method_json.push_back(mj);
    if (skipped.empty() && !s.wall_s.empty()) samples.push_back(std::move(s));
  }
  if (samples.empty()) {
    std::string why;
    for (const auto& mj : method_json) {
      why += "\n  " + mj["name"].get<std::string>() + ": " +
             (mj["skipped"].is_null() ? std::string("every run failed")
                                      : mj["skipped"].get<std::string>());
    }
    const std::string message = "compare " + args.scene + ": no method produced a run:" + why;
    // Nothing was written: a folder this command made goes again.
    std::error_code ec;
    if (!existed) std::filesystem::remove_all(out, ec);
    if (failed_runs > 0) throw RunError(message);
    throw InputError(message);
  }

  const stats::Comparison c = stats::compare(samples, stats::default_reference(samples));
  nlohmann::json j;
  j["scene_file"] = args.scene;
  j["scene"] = scene_to_json(scene);
  j["revision"] = std::string(git_revision());
  j["base_seed"] = args.seed;
  j["seeds"] = seeds;
  j["reference"] = c.methods[c.reference];
  for (auto& mj : method_json) {
    for (std::size_t i = 0; i < c.methods.size(); ++i) {
      if (c.methods[i] == mj["name"]) mj["wall_s"] = summary_json(c.wall_s[i]);
    }
  }
  j["methods"] = method_json;
  nlohmann::json metrics = nlohmann::json::object();
  for (const auto& row : c.metrics) {
    nlohmann::json r = nlohmann::json::object();
    for (std::size_t i = 0; i < c.methods.size(); ++i) {
      nlohmann::json entry = summary_json(row.per_method[i]);
      if (i != c.reference && !entry.is_null() && row.per_method[c.reference].n > 0) {
        entry["difference"] = row.vs_reference[i].difference;
        entry["welch_p"] = p_json(row.vs_reference[i].welch_p);
        entry["ks_p"] = p_json(row.vs_reference[i].ks_p);
      }
      r[c.methods[i]] = entry;
    }
    metrics[row.metric] = r;
  }
  j["metrics"] = metrics;
  write_file_atomic(out / "compare.json", j.dump(2) + "\n");

  std::ostringstream title;
  title << "compare: " << scene.name << " (" << seeds.size() << " seeds from base seed "
        << args.seed << ", revision " << git_revision() << ")";
  std::string md = stats::comparison_markdown(c, title.str());
  std::string notes;
  for (const auto& mj : method_json) {
    if (!mj["skipped"].is_null())
      notes += "- " + mj["name"].get<std::string>() +
               " skipped: " + mj["skipped"].get<std::string>() + "\n";
    for (const auto& f : mj["failed"]) {
      notes += "- " + mj["name"].get<std::string>() + " seed " +
               std::to_string(f["seed"].get<std::uint64_t>()) +
               " failed: " + f["message"].get<std::string>() + "\n";
    }
  }
  if (!notes.empty()) md += "\n## Runs left out\n\n" + notes;
  write_file_atomic(out / "compare.md", md);
  if (!args.quiet) {
    for (const auto& mj : method_json) {
      if (!mj["skipped"].is_null())
        std::cerr << "compare: " << mj["name"].get<std::string>() << " skipped ("
                  << mj["skipped"].get<std::string>() << ")\n";
    }
    std::cerr << "compare: " << c.methods.size() << " method(s), " << c.metrics.size()
              << " metrics -> " << (out / "compare.json").string() << ", "
              << (out / "compare.md").string() << "\n";
  }
  if (failed_runs > 0) {
    std::cerr << "compare: " << failed_runs << " run(s) failed (listed in compare.md)\n";
    return 1;
  }
  return 0;
}

}  // namespace

void add_compare_command(CLI::App& cli, Action& chosen) {
  auto* cmd = cli.add_subcommand("compare", "Run several methods over several seeds and compare");
  auto args = std::make_shared<CompareArgs>();
  cmd->add_option("SCENE", args->scene, "Scene file")->required();
  cmd->add_option("--methods", args->methods,
                  "Comma-separated methods (default dem,deposition,ls)");
  cmd->add_option("--seeds", args->seeds, "Independent seeds per method (default 5)")
      ->check(CLI::Range(1, 10000));  // as a sweep file's seeds
  cmd->add_option("--seed", args->seed,
                  "Base seed (default 1): run k of every method uses the k-th seed derived from it")
      ->check(seed_value);
  cmd->add_option("--out", args->out, "Output folder (default compare)");
  cmd->add_option("--set", args->overrides, "Override a scene key: section.key=value (repeatable)");
  cmd->add_option("--threads", args->threads, "Runs at once (default: one per core)")
      ->check(CLI::Range(1, 256));
  cmd->add_flag("--quiet", args->quiet, "No progress on stderr");
  cmd->add_flag("--overwrite", args->overwrite,
                "Reuse a non-empty --out: remove what an earlier compare wrote there first");
  cmd->callback([&chosen, args] { chosen = [args] { return compare_command(*args); }; });
}

}  // namespace beadpack::app
