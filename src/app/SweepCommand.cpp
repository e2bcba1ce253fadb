// Copyright (c) 2026 the beadpack authors
// SPDX-License-Identifier: MIT
//
// beadpack sweep SWEEP.toml --out DIR
// Runs the grid of a sweep file (format: scene/SweepFile.hpp) — every point × method × seed
// into DIR/point-<i>/<method>/seed-<k>/ — and writes DIR/sweep.json (every metric's summary
// per point and method) and DIR/sweep.csv (one row per point and method: the parameter
// values, then mean and sd of each chosen metric).
#include <algorithm>
#include <fstream>
#include <iostream>
#include <map>
#include <memory>
#include <optional>
#include <set>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "app/Batch.hpp"
#include "app/Commands.hpp"
#include "app/ExitCodes.hpp"
#include "app/Mpi.hpp"
#include "app/RunPipeline.hpp"
#include "core/Errors.hpp"
#include "core/Interrupt.hpp"
#include "core/Version.hpp"
#include "io/AtomicFile.hpp"
#include "scene/EnumNames.hpp"
#include "scene/Population.hpp"
#include "scene/SceneFile.hpp"
#include "scene/SceneJson.hpp"
#include "scene/SweepFile.hpp"
#include "stats/Compare.hpp"

namespace beadpack::app {

namespace {

struct SweepArgs {
  std::string sweep;
  std::string out = "sweep";
  unsigned threads = 0;
  bool quiet = false;
  bool resume = false;
  bool overwrite = false;
  bool quick = false;
  bool dry_run = false;
  bool partial = false;           ///< --partial: summarise the finished runs, start none
  std::string shard;              ///< "I/N" as given; empty: every run
  std::string methods;            ///< --methods: a subset of the file's methods; empty: all of them
  double checkpoint_every = 0.0;  ///< --checkpoint-every: wall seconds; 0: only on a signal
  std::vector<std::string> reuse_builds;  ///< --reuse-build: other builds' finished runs to keep
  /// merge: the shard folders whose runs are gathered into `out` (no run is started).
  std::vector<std::string> merge_from;
};

// --shard I/N: the I-th (1-based) of N disjoint slices of the runs, job j going to slice
// j mod N, so that slices are balanced across points and methods alike.
struct ShardSpec {
  std::size_t index = 0;  ///< 0-based
  std::size_t count = 1;
};

ShardSpec parse_shard(const std::string& text) {
  const auto slash = text.find('/');
  const auto number = [&](const std::string& part) -> std::size_t {
    if (part.empty() || part.size() > 6 ||
        part.find_first_not_of("0123456789") != std::string::npos)
      return 0;
    return static_cast<std::size_t>(std::stoul(part));
  };
  const std::size_t i = slash == std::string::npos ? 0 : number(text.substr(0, slash));
  const std::size_t n = slash == std::string::npos ? 0 : number(text.substr(slash + 1));
  if (i == 0 || n == 0 || i > n) {
    throw InputError("--shard: '" + text +
                     "' is not a slice; allowed: I/N with whole numbers 1 <= I <= N <= 999999 "
                     "(for example --shard 2/8 for the second of eight)");
  }
  return {i - 1, n};
}

std::string shard_file_name(const ShardSpec& spec) {
  return "shard-" + std::to_string(spec.index + 1) + "-of-" + std::to_string(spec.count) + ".json";
}

// A sweep's metrics are report.json (or run.json, "run.") keys; their first segment is known
// before any run: one of the keys every report holds or an observable's.
void check_metric_names(const Sweep& sweep, const std::string& origin) {
  std::vector<std::string> heads = {
      "packing_fraction", "coordination_exact", "contacts", "contact_gap",
      "capillary_radius", "particles",          "run"};
  for (const auto& [observable, name] : observable_names) heads.emplace_back(name);
  for (const auto& metric : sweep.metrics) {
    const std::string head = metric.substr(0, metric.find('.'));
    if (std::find(heads.begin(), heads.end(), head) != heads.end() && metric != "run") continue;
    std::string allowed;
    for (const auto& h : heads) allowed += (allowed.empty() ? "" : ", ") + h;
    throw InputError(origin + ": metrics: '" + metric +
                     "' is no report.json or run.json metric; a metric is a dotted key such as "
                     "packing_fraction.sensor or run.wall_s, starting with one of: " +
                     allowed);
  }
}

std::string csv_cell(const std::string& s) {
  if (s.find_first_of(",\"\n") == std::string::npos) return s;
  std::string out = "\"";
  for (char c : s) out += c == '"' ? std::string("\"\"") : std::string(1, c);
  return out + "\"";
}

std::string csv_number(double v) { return format_value(v); }

int sweep_command(const SweepArgs& args) {
  std::optional<ShardSpec> shard =
      args.shard.empty() ? std::nullopt : std::optional<ShardSpec>(parse_shard(args.shard));
  const bool merging = !args.merge_from.empty();
  // Under mpirun every rank runs its own shard into --out; rank 0 then merges (app/Mpi.hpp).
  const MpiWorld world = mpi_world();
  const bool mpi = world.size > 1 && !merging && !args.dry_run;
  if (mpi && args.partial)
    throw InputError("--partial: reads the folder and starts no run; run it without mpirun");
  if (mpi) {
    if (shard)
      throw InputError("--shard: under mpirun each rank takes its own shard; drop --shard");
    shard = ShardSpec{static_cast<std::size_t>(world.rank), static_cast<std::size_t>(world.size)};
  }
  const Sweep full = load_sweep(args.sweep);
  Sweep sweep = args.quick ? full.quick_setting(args.sweep) : full;
  if (!args.methods.empty()) {
    // The fast methods of a study now, the slow one later into the same --out (--resume):
    // finished runs are kept, so the later sweep.json is the whole study's.
    if (shard || merging)
      throw InputError("--methods " + args.methods +
                       ": not with --shard or merge (every shard must run the file's methods)");
    std::vector<std::string> chosen;
    for (const Method m : parse_methods(args.methods)) {
      const std::string name(method_name(m));
      if (std::find(sweep.methods.begin(), sweep.methods.end(), name) == sweep.methods.end()) {
        std::string listed;
        for (const auto& known : sweep.methods) listed += (listed.empty() ? "" : ", ") + known;
        throw InputError("--methods " + args.methods + ": '" + name + "' is not one of " +
                         args.sweep + "'s methods (" + listed + ")");
      }
      chosen.push_back(name);
    }
    sweep.methods = chosen;
  }
  check_metric_names(sweep, args.sweep);
  std::vector<Method> methods;
  for (const auto& m : sweep.methods) {
    try {
      methods.push_back(parse_method(m));
    } catch (const InputError& e) {
      throw InputError(args.sweep + ": methods: " + e.what());
    }
  }
  const std::vector<SweepPoint> points = sweep.points();
  // Every point's scene is read and validated before the first run starts.
  std::vector<Scene> scenes;
  scenes.reserve(points.size());
  for (const auto& p : points) {
    try {
      scenes.push_back(load_scene(sweep.scene, p.overrides));
    } catch (const InputError& e) {
      throw InputError(args.sweep + ": point " + std::to_string(p.index) + ": " + e.what());
    }
  }
  if (args.dry_run) {
    // The plan, from the validated scenes: what a run would do, before hours are spent on it.
    std::size_t beads = 0;
    for (const auto& scene : scenes) beads += planned_count(scene);
    std::cout << "sweep " << sweep.name << " (" << (sweep.is_quick ? "quick" : "full")
              << " setting): " << points.size() << " point(s) x " << methods.size()
              << " method(s) x " << sweep.seeds
              << " seed(s) = " << points.size() * methods.size() * sweep.seeds << " run(s), "
              << beads * methods.size() * sweep.seeds << " beads packed in all\n";
    for (std::size_t p = 0; p < points.size(); ++p) {
      std::cout << "  point-" << p << ": " << planned_count(scenes[p]) << " beads";
      for (const auto& [column, text] : points[p].cells) std::cout << ", " << column << "=" << text;
      std::cout << "\n";
    }
    return 0;
  }
  const std::filesystem::path out(args.out);
  // What an earlier sweep wrote: its two files and a folder per point.
  const auto earlier = [](const std::filesystem::path& name) {
    return name == "sweep.json" || name == "sweep.csv" || name.string().starts_with("point-");
  };
  // --resume continues in the folder an interrupted sweep left: nothing in it is removed,
  // and only the runs finished_run (app/Batch.hpp) recognises as this sweep's are kept.
  // Shards of one sweep may share a folder (a batch array on a shared file system): a shard
  // removes nothing, and each run folder is written whole or not at all. merge reads the
  // folder the shards' runs were gathered into.
  bool existed = std::filesystem::exists(out);
  if (args.partial) {
    // --partial reads a folder a sweep is writing: it makes none (nor removes one), so it
    // can never race that sweep over the folder's existence.
    if (!std::filesystem::is_directory(out)) {
      throw InputError("--partial: " + out.string() +
                       ": no such folder; --partial summarises the --out folder of a sweep "
                       "started earlier");
    }
  } else if (args.resume || shard || merging) {
    ensure_directory(out);
  } else {
    existed = prepare_batch_folder(out, args.overwrite, earlier, "sweep");
  }
  std::vector<std::uint64_t> seeds;
  for (std::size_t k = 1; k <= sweep.seeds; ++k)
    seeds.push_back(stats::derived_seed(sweep.seed, k));

  // A run stopped by SIGINT or SIGTERM leaves its checkpoint in its folder, and this command
  // continues it there (app/Batch.hpp).
  std::string resume =
      "beadpack sweep " + args.sweep + (args.quick ? " --quick" : "") + " --out " + args.out +
      (args.methods.empty() ? "" : " --methods " + args.methods) +
      (args.shard.empty() ? "" : " --shard " + args.shard) +
      (args.checkpoint_every > 0.0 ? " --checkpoint-every " + format_value(args.checkpoint_every)
                                   : "") +
      " --resume";
  for (const auto& other : args.reuse_builds) resume += " --reuse-build " + other;
  set_interrupt_message("beadpack: interrupted; continue with: " + resume);
  std::vector<BatchJob> jobs;
  for (std::size_t p = 0; p < points.size(); ++p) {
    for (std::size_t m = 0; m < methods.size(); ++m) {
      const std::string name(method_name(methods[m]));
      for (std::size_t k = 0; k < seeds.size(); ++k) {
        const std::string folder = "point-" + std::to_string(p);
        // A method skipped at one point (say the scene leaves no sensor) may run at others:
        // the skip group is the (point, method) pair.
        jobs.push_back({&scenes[p], methods[m], seeds[k],
                        out / folder / name / ("seed-" + std::to_string(k + 1)),
                        p * methods.size() + m,
                        folder + " " + name + " seed-" + std::to_string(k + 1), args.resume, resume,
                        args.checkpoint_every, args.reuse_builds});
      }
    }
  }
  if (shard) {
    std::vector<std::size_t> mine;
    for (std::size_t j = shard->index; j < jobs.size(); j += shard->count) mine.push_back(j);
    std::vector<BatchJob> slice;
    for (std::size_t j : mine) slice.push_back(jobs[j]);
    // Ranks on one machine share its cores.
    const unsigned cores =
        std::max(1u, std::thread::hardware_concurrency() / static_cast<unsigned>(world.local_size));
    const unsigned threads = batch_threads(slice.size(), args.threads > 0 ? args.threads : cores);
    if (!args.quiet) {
      std::cerr << "sweep " << sweep.name << (sweep.is_quick ? " (quick setting)" : "")
                << ": shard " << shard->index + 1 << " of " << shard->count << ", " << slice.size()
                << " of " << jobs.size() << " run(s) on " << threads << " thread(s)\n";
    }
    const std::vector<BatchOutcome> done =
        run_batch(slice, threads, args.quiet || world.rank > 0, cores);
    // The shard's record: which runs it owned and what became of them; merge needs every
    // shard's (a run missing from the folders must be one a shard failed or skipped).
    nlohmann::json manifest;
    manifest["sweep_file"] = args.sweep;
    manifest["setting"] = sweep.is_quick ? "quick" : "full";
    manifest["revision"] = std::string(git_revision());
    manifest["shard"] = {{"index", shard->index + 1}, {"count", shard->count}};
    manifest["jobs"] = jobs.size();
    nlohmann::json runs = nlohmann::json::array();
    std::size_t failed = 0;
    for (std::size_t k = 0; k < mine.size(); ++k) {
      const BatchOutcome& o = done[k];
      const char* status = o.status == BatchOutcome::Status::Done     ? "done"
                           : o.status == BatchOutcome::Status::Failed ? "failed"
                                                                      : "skipped";
      failed += o.status == BatchOutcome::Status::Failed ? 1 : 0;
      runs.push_back({{"job", mine[k]},
                      {"dir", std::filesystem::relative(jobs[mine[k]].dir, out).generic_string()},
                      {"status", status},
                      {"message", o.message}});
    }
    manifest["runs"] = runs;
    write_file_atomic(out / shard_file_name(*shard), manifest.dump(2) + "\n");
    if (mpi) {
      // Every rank's record is on disk before rank 0 reads them all.
      mpi_barrier();
      int code = 0;
      if (world.rank == 0) {
        SweepArgs merged = args;
        merged.shard.clear();
        for (std::size_t i = 0; i < shard->count; ++i)
          merged.merge_from.push_back((out / shard_file_name({i, shard->count})).string());
        // The other ranks wait in mpi_max below: an error here must not leave them there.
        code = exit_code_of([&] { return sweep_command(merged); });
      }
      return mpi_max(failed > 0 ? std::max(code, 1) : code);
    }
    if (!args.quiet) {
      std::cerr << "sweep: shard " << shard->index + 1 << " of " << shard->count << " -> "
                << (out / shard_file_name(*shard)).string() << "; `beadpack merge` writes the "
                << "summaries once every shard is done\n";
    }
    return failed > 0 ? 1 : 0;
  }
  std::vector<BatchOutcome> outcomes;
  // --partial: the runs not finished yet (pending[j]); they count in no summary.
  std::vector<char> pending(jobs.size(), 0);
  std::size_t pending_runs = 0;
  if (args.partial) {
    // A days-long sweep read while it runs: run.json is written last, so a run still
    // packing (or never started) is pending, never half-read. A (point, method) the sweep
    // skips for a scene the method cannot run (check_runnable, before any work) is skipped
    // here too; a run that failed left nothing and is pending, as --resume would redo it.
    // Per (point, method) group: why check_runnable refuses its scene, empty when it runs.
    std::map<std::size_t, std::string> refusal;
    const auto refused = [&](const BatchJob& job) -> const std::string& {
      auto it = refusal.find(job.group);
      if (it == refusal.end()) {
        std::string why;
        try {
          check_runnable(*job.scene, job.method);
        } catch (const InputError& e) {
          why = e.what();
        }
        it = refusal.emplace(job.group, std::move(why)).first;
      }
      return it->second;
    };
    for (std::size_t j = 0; j < jobs.size(); ++j) {
      if (auto run = finished_run(jobs[j])) {
        outcomes.push_back(std::move(*run));
        continue;
      }
      BatchOutcome o;  // Skipped, with the refusal's message, unless it is pending
      o.message = refused(jobs[j]);
      if (o.message.empty()) {
        pending[j] = 1;
        ++pending_runs;
      }
      outcomes.push_back(std::move(o));
    }
    if (pending_runs == 0) {
      throw InputError(args.sweep + ": --partial: no run of the sweep in " + out.string() +
                       " is pending; `beadpack sweep " + args.sweep + " --out " + args.out +
                       " --resume` (with the same options) writes its whole summaries. Nothing "
                       "written");
    }
  } else if (merging) {
    // Every run must be in the folder, finished by this build, or listed by its shard as
    // failed or skipped: the summaries are then those one uninterrupted sweep writes.
    std::map<std::size_t, BatchOutcome> listed;
    for (const auto& file : args.merge_from) {
      std::ifstream in(file);
      const auto m = nlohmann::json::parse(in);
      for (const auto& r : m["runs"]) {
        if (r["status"] == "done") continue;
        BatchOutcome o;
        o.status =
            r["status"] == "failed" ? BatchOutcome::Status::Failed : BatchOutcome::Status::Skipped;
        o.message = r["message"].get<std::string>();
        listed[r["job"].get<std::size_t>()] = o;
      }
    }
    std::vector<std::string> missing;
    for (std::size_t j = 0; j < jobs.size(); ++j) {
      if (auto run = finished_run(jobs[j])) {
        outcomes.push_back(std::move(*run));
      } else if (const auto it = listed.find(j); it != listed.end()) {
        outcomes.push_back(it->second);
      } else {
        outcomes.emplace_back();
        missing.push_back(jobs[j].dir.string());
      }
    }
    if (!missing.empty()) {
      throw InputError("merge: " + std::to_string(missing.size()) + " of " +
                       std::to_string(jobs.size()) +
                       " run(s) are neither finished in the folders (by this build: " +
                       std::string(git_revision()) +
                       ") nor listed as failed by a shard; first: " + missing.front());
    }
  } else {
    const unsigned threads = batch_threads(jobs.size(), args.threads);
    if (!args.quiet) {
      std::cerr << "sweep " << sweep.name << (sweep.is_quick ? " (quick setting)" : "") << ": "
                << points.size() << " point(s) x " << methods.size() << " method(s) x "
                << seeds.size() << " seed(s) on " << threads << " thread(s)\n";
    }
    outcomes = run_batch(jobs, threads, args.quiet);
  }

  // Per point and method: the metric samples of the runs that finished.
  struct Cell {
    stats::MethodSamples samples;
    std::vector<std::string> failed;
    std::string skipped;
    std::size_t pending = 0;
  };
  std::vector<std::vector<Cell>> cells(points.size(), std::vector<Cell>(methods.size()));
  std::set<std::string> all_metrics;
  std::size_t failed_runs = 0;
  std::size_t done_runs = 0;
  std::size_t i = 0;
  for (std::size_t p = 0; p < points.size(); ++p) {
    for (std::size_t m = 0; m < methods.size(); ++m) {
      Cell& cell = cells[p][m];
      cell.samples.method = std::string(method_name(methods[m]));
      for (std::size_t k = 0; k < seeds.size(); ++k, ++i) {
        const BatchOutcome& o = outcomes[i];
        if (pending[i] != 0) {
          ++cell.pending;
        } else if (o.status == BatchOutcome::Status::Skipped) {
          cell.skipped = o.message;
        } else if (o.status == BatchOutcome::Status::Failed) {
          cell.failed.push_back("seed " + std::to_string(jobs[i].seed) + ": " + o.message);
          ++failed_runs;
        } else {
          ++done_runs;
          cell.samples.wall_s.push_back(o.wall_s);
          for (const auto& [name, value] : o.metrics) {
            cell.samples.metrics[name].push_back(value);
            all_metrics.insert(name);
          }
        }
      }
    }
  }
  if (done_runs == 0 && args.partial) {
    throw InputError(args.sweep + ": --partial: no run of the sweep has finished in " +
                     out.string() + " yet (" + std::to_string(pending_runs) + " of " +
                     std::to_string(jobs.size()) +
                     " pending); nothing written. A run counts once its folder holds the "
                     "run.json of the same method, seed and scene by this build or a "
                     "--reuse-build one: give the running sweep's --quick, --methods and "
                     "--reuse-build");
  }
  if (done_runs == 0) {
    std::string why;
    for (std::size_t m = 0; m < methods.size(); ++m) {
      why += "\n  " + std::string(method_name(methods[m])) + ": " +
             (cells[0][m].skipped.empty() ? std::string("every run failed") : cells[0][m].skipped);
    }
    const std::string message = args.sweep + ": no run of the sweep finished:" + why;
    // Nothing was written: a folder this command made goes again.
    std::error_code ec;
    if (!existed) std::filesystem::remove_all(out, ec);
    if (failed_runs > 0) throw RunError(message);
    throw InputError(message);
  }

  nlohmann::json j;
  j["name"] = sweep.name;
  j["sweep_file"] = args.sweep;
  j["scene_file"] = sweep.scene.string();
  j["revision"] = std::string(git_revision());
  // Finished runs of these builds were kept (--reuse-build); each run.json names its own.
  if (!args.reuse_builds.empty()) j["reused_builds"] = args.reuse_builds;
  j["base_seed"] = sweep.seed;
  j["seeds"] = seeds;
  j["methods"] = sweep.methods;
  j["set"] = sweep.set;
  j["setting"] = sweep.is_quick ? "quick" : "full";
  // Only a --partial summary says so: a finished sweep's sweep.json keeps its keys.
  if (args.partial) {
    j["partial"] = true;
    j["runs_finished"] = done_runs;
    j["runs_pending"] = pending_runs;
  }
  nlohmann::json params = nlohmann::json::array();
  for (const auto& p : sweep.parameters) {
    nlohmann::json values = nlohmann::json::array();
    for (const auto& v : p.values) values.push_back(v.toml);
    params.push_back({{"keys", p.keys}, {"values", values}});
  }
  j["parameters"] = params;
  nlohmann::json point_json = nlohmann::json::array();
  for (std::size_t p = 0; p < points.size(); ++p) {
    nlohmann::json pj;
    pj["index"] = p;
    pj["overrides"] = points[p].overrides;
    nlohmann::json values = nlohmann::json::object();
    for (const auto& [column, text] : points[p].cells) values[column] = text;
    pj["parameters"] = values;
    pj["scene"] = scene_to_json(scenes[p]);
    nlohmann::json mj = nlohmann::json::object();
    for (std::size_t m = 0; m < methods.size(); ++m) {
      const Cell& cell = cells[p][m];
      nlohmann::json c;
      c["runs"] = cell.samples.wall_s.size();
      c["failed"] = cell.failed;
      c["skipped"] = cell.skipped.empty() ? nlohmann::json(nullptr) : nlohmann::json(cell.skipped);
      if (args.partial) c["pending"] = cell.pending;
      c["wall_s"] = summary_json(stats::summarize(cell.samples.wall_s));
      nlohmann::json metrics = nlohmann::json::object();
      for (const auto& [name, values] : cell.samples.metrics)
        metrics[name] = summary_json(stats::summarize(values));
      c["metrics"] = metrics;
      mj[cell.samples.method] = c;
    }
    pj["methods"] = mj;
    point_json.push_back(pj);
  }
  j["points"] = point_json;
  write_file_atomic(out / "sweep.json", j.dump(2) + "\n");

  // sweep.csv: the chosen metrics (or all), mean and sd; empty cells where a run is missing.
  const std::vector<std::string> columns =
      sweep.metrics.empty() ? std::vector<std::string>(all_metrics.begin(), all_metrics.end())
                            : sweep.metrics;
  for (const auto& name : sweep.metrics) {
    if (!all_metrics.contains(name) && !args.quiet) {
      std::cerr << "sweep: metric '" << name << "' (" << args.sweep
                << ": metrics) is in no report\n";
    }
  }
  // Parameter columns: the union over the points in first-seen order (two values of one
  // key may be tables with different entries); a point without one leaves it empty.
  std::vector<std::string> parameter_columns;
  for (const auto& p : points) {
    for (const auto& [column, text] : p.cells) {
      if (std::find(parameter_columns.begin(), parameter_columns.end(), column) ==
          parameter_columns.end()) {
        parameter_columns.push_back(column);
      }
    }
  }
  std::ostringstream csv;
  csv << "point,method";
  for (const auto& column : parameter_columns) csv << "," << csv_cell(column);
  csv << ",runs";
  for (const auto& name : columns)
    csv << "," << csv_cell(name + ".mean") << "," << csv_cell(name + ".sd");
  csv << "\n";
  for (std::size_t p = 0; p < points.size(); ++p) {
    for (std::size_t m = 0; m < methods.size(); ++m) {
      const Cell& cell = cells[p][m];
      csv << p << "," << cell.samples.method;
      for (const auto& column : parameter_columns) {
        csv << ",";
        for (const auto& [c, text] : points[p].cells) {
          if (c == column) csv << csv_cell(text);
        }
      }
      csv << "," << cell.samples.wall_s.size();
      for (const auto& name : columns) {
        const auto it = cell.samples.metrics.find(name);
        if (it == cell.samples.metrics.end() || it->second.empty()) {
          csv << ",,";
          continue;
        }
        const stats::Summary s = stats::summarize(it->second);
        csv << "," << csv_number(s.mean) << "," << csv_number(s.sd);
      }
      csv << "\n";
    }
  }
  write_file_atomic(out / "sweep.csv", csv.str());
  if (!args.quiet) {
    std::cerr << "sweep: " << done_runs << " run(s)";
    if (args.partial) {
      std::cerr << " of " << jobs.size() << " (partial summary: " << pending_runs
                << " still pending)";
    }
    std::cerr << " -> " << (out / "sweep.json").string() << ", " << (out / "sweep.csv").string()
              << "\n";
  }
  if (failed_runs > 0) {
    std::cerr << "sweep: " << failed_runs << " run(s) failed (listed in sweep.json)\n";
    return 1;
  }
  return 0;
}

struct MergeArgs {
  std::vector<std::string> folders;
  std::string out;
  bool quiet = false;
};

// beadpack merge DIR...: the summaries of a sharded sweep, as one uninterrupted run of it
// writes them. The shards' records say which sweep file and setting they ran; every shard
// must be there, each once, made by this build.
int merge_command(const MergeArgs& args) {
  struct Record {
    std::filesystem::path folder;
    std::filesystem::path file;
    nlohmann::json json;
  };
  std::vector<Record> records;
  for (const auto& folder : args.folders) {
    if (!std::filesystem::is_directory(folder))
      throw InputError(folder +
                       ": not a folder; merge takes the --out folders of `beadpack "
                       "sweep --shard I/N`");
    std::size_t found = 0;
    for (const auto& entry : std::filesystem::directory_iterator(folder)) {
      const std::string name = entry.path().filename().string();
      if (!name.starts_with("shard-") || entry.path().extension() != ".json") continue;
      std::ifstream in(entry.path());
      const auto j = nlohmann::json::parse(in, nullptr, false);
      if (j.is_discarded() || !j.contains("sweep_file") || !j.contains("shard") ||
          !j.contains("runs") || !j.contains("setting") || !j.contains("revision"))
        throw InputError(entry.path().string() + ": not a shard record of beadpack sweep");
      records.push_back({folder, entry.path(), j});
      ++found;
    }
    if (found == 0)
      throw InputError(folder + ": holds no shard-I-of-N.json; is it the --out of `beadpack " +
                       "sweep --shard I/N`?");
  }
  const nlohmann::json& first = records.front().json;
  const std::size_t count = first["shard"]["count"].get<std::size_t>();
  std::vector<int> seen(count, 0);
  for (const auto& r : records) {
    const auto differs = [&](const char* key) { return r.json[key] != first[key]; };
    if (differs("sweep_file") || differs("setting") || r.json["shard"]["count"] != count)
      throw InputError(r.file.string() + ": shard of " + r.json["sweep_file"].dump() + " (" +
                       r.json["setting"].get<std::string>() + " setting, " +
                       r.json["shard"]["count"].dump() + " shards), but " +
                       records.front().file.string() + " is of " + first["sweep_file"].dump() +
                       " (" + first["setting"].get<std::string>() + ", " + std::to_string(count) +
                       "): merge the shards of one sweep");
    if (r.json["revision"] != std::string(git_revision()))
      throw InputError(r.file.string() + ": made by build " + r.json["revision"].dump() +
                       "; this is " + std::string(git_revision()) +
                       ": merge with the build that ran the shards");
    const std::size_t index = r.json["shard"]["index"].get<std::size_t>();
    if (index < 1 || index > count || ++seen[index - 1] > 1)
      throw InputError(r.file.string() + ": shard " + std::to_string(index) + " of " +
                       std::to_string(count) + " is given twice or is out of range");
  }
  std::string missing;
  for (std::size_t i = 0; i < count; ++i) {
    if (seen[i] == 0) missing += (missing.empty() ? "" : ", ") + std::to_string(i + 1);
  }
  if (!missing.empty())
    throw InputError("merge: shard(s) " + missing + " of " + std::to_string(count) +
                     " missing: run `beadpack sweep " + first["sweep_file"].get<std::string>() +
                     " --shard I/" + std::to_string(count) + "` for each first");
  const std::filesystem::path out = args.out.empty() ? std::filesystem::path(args.folders.front())
                                                     : std::filesystem::path(args.out);
  ensure_directory(out);
  SweepArgs sweep;
  sweep.sweep = first["sweep_file"].get<std::string>();
  sweep.out = out.string();
  sweep.quick = first["setting"] == "quick";
  sweep.quiet = args.quiet;
  for (const auto& r : records) {
    // Runs a shard finished elsewhere are copied in; the folder's own stay.
    if (!std::filesystem::equivalent(r.folder, out)) {
      for (const auto& run : r.json["runs"]) {
        if (run["status"] != "done") continue;
        const std::filesystem::path dir = run["dir"].get<std::string>();
        std::filesystem::create_directories((out / dir).parent_path());
        std::filesystem::copy(r.folder / dir, out / dir,
                              std::filesystem::copy_options::recursive |
                                  std::filesystem::copy_options::overwrite_existing);
      }
    }
    sweep.merge_from.push_back(r.file.string());
  }
  if (!std::filesystem::exists(sweep.sweep))
    throw InputError(sweep.sweep +
                     ": the sweep file the shards ran cannot be read from here; "
                     "run merge in the folder the shards were started in");
  return sweep_command(sweep);
}

}  // namespace

void add_merge_command(CLI::App& cli, Action& chosen) {
  auto* cmd = cli.add_subcommand(
      "merge", "Write the summaries (sweep.json, sweep.csv) of a sweep run in shards");
  auto args = std::make_shared<MergeArgs>();
  cmd->add_option("DIR", args->folders, "The --out folders of `beadpack sweep --shard I/N`")
      ->required();
  cmd->add_option("--out", args->out,
                  "Folder for the merged sweep (default: the first DIR); runs of the other "
                  "folders are copied into it");
  cmd->add_flag("--quiet", args->quiet, "No progress on stderr");
  cmd->callback([&chosen, args] { chosen = [args] { return merge_command(*args); }; });
}

void add_sweep_command(CLI::App& cli, Action& chosen) {
  auto* cmd = cli.add_subcommand("sweep", "Run a parameter sweep described by a sweep file");
  auto args = std::make_shared<SweepArgs>();
  cmd->add_option("SWEEP", args->sweep, "Sweep file (TOML)")->required();
  cmd->add_option("--out", args->out, "Output folder (default sweep)");
  cmd->add_option("--threads", args->threads, "Runs at once (default: one per core)")
      ->check(CLI::Range(1, 256));
  cmd->add_flag("--quiet", args->quiet, "No progress on stderr");
  auto* resume =
      cmd->add_flag("--resume", args->resume,
                    "Continue an interrupted sweep into the same --out: a run whose folder holds "
                    "this build's finished run of the same scene and seed is reused, not redone, "
                    "and one interrupted while it packed goes on from its checkpoint.bin");
  cmd->add_option("--reuse-build", args->reuse_builds,
                  "With --resume: also reuse finished runs made by this other build (its "
                  "revision as run.json gives it; repeatable), once you have checked with cmp "
                  "that it makes the same packings. Its checkpoints are not continued. Not with "
                  "--shard (merge would not know the other build)")
      ->needs(resume)
      ->check([](const std::string& rev) {
        return rev.empty() || rev.find_first_of(" \t\n") != std::string::npos
                   ? std::string(
                         "a build's revision, as run.json's \"revision\" gives it "
                         "(no spaces)")
                   : std::string();
      });
  cmd->add_option("--checkpoint-every", args->checkpoint_every,
                  "Also write each running run's checkpoint every SECONDS of wall time, so that "
                  "a sweep killed outright (SIGKILL, a lost machine) continues with --resume from "
                  "there (SIGINT/SIGTERM always write one)")
      ->check(CLI::PositiveNumber);
  cmd->add_flag("--overwrite", args->overwrite,
                "Reuse a non-empty --out: remove what an earlier sweep wrote there first")
      ->excludes("--resume");
  cmd->add_flag("--quick", args->quick,
                "Run the sweep file's quick setting (its [quick] table and quick_values): "
                "fewer seeds, methods or beads, for a first look or a smoke test");
  cmd->add_option("--methods", args->methods,
                  "Run only these of the sweep file's methods (comma-separated); the others "
                  "can follow into the same --out with --resume");
  cmd->add_option("--shard", args->shard,
                  "Run only the I-th of N disjoint slices of the runs (I/N, e.g. 3/8: a batch "
                  "array's task); `beadpack merge` then writes the summaries")
      ->excludes("--overwrite")
      ->excludes("--reuse-build");
  cmd->add_flag("--dry-run", args->dry_run,
                "Validate every point's scene and print the plan (points, runs, beads); run "
                "nothing, write nothing");
  cmd->add_flag("--partial", args->partial,
                "With --resume: start no run; write sweep.json and sweep.csv of the runs "
                "finished so far in the existing --out (sweep.json counts the pending ones, "
                "failed runs among them), to read a long sweep while it runs. The sweep writes "
                "the whole summaries at its end; refused when no run is pending")
      ->needs(resume)
      ->excludes("--shard")
      ->excludes("--dry-run");
  cmd->callback([&chosen, args] { chosen = [args] { return sweep_command(*args); }; });
}

}  // namespace beadpack::app
