// Copyright (c) 2026 the beadpack authors
// SPDX-License-Identifier: MIT
#include "app/Batch.hpp"

#include <omp.h>

#include <algorithm>
#include <atomic>
#include <exception>
#include <fstream>
#include <iostream>
#include <mutex>
#include <set>
#include <sstream>
#include <thread>

#include "app/RunCheckpoints.hpp"
#include "app/RunPipeline.hpp"
#include "core/Errors.hpp"
#include "core/Version.hpp"
#include "io/AtomicFile.hpp"
#include "io/Checkpoint.hpp"
#include "scene/SceneFile.hpp"
#include "scene/SceneJson.hpp"
#include "stats/Compare.hpp"

namespace beadpack::app {

namespace {

bool ends_with(const std::string& s, const std::string& tail) {
  return s.size() >= tail.size() && s.compare(s.size() - tail.size(), tail.size(), tail) == 0;
}

void flatten(const nlohmann::json& j, const std::string& prefix, Metrics& out) {
  if (j.is_object()) {
    for (const auto& [key, value] : j.items()) {
      flatten(value, prefix.empty() ? key : prefix + "." + key, out);
    }
  } else if (j.is_boolean()) {
    out[prefix] = j.get<bool>() ? 1.0 : 0.0;
  } else if (j.is_number()) {
    out[prefix] = j.get<double>();
  }
  // arrays, strings and nulls are not metrics
}

// The state `job` left in its folder when an interrupt stopped it: the checkpoint of this build
// for this very method, seed and scene, else none (the job then starts afresh and a later
// interrupt replaces the file).
std::optional<std::string> saved_state(const BatchJob& job, const Checkpoint& identity) {
  const std::filesystem::path path = job.dir / checkpoint_file_name;
  std::error_code ec;
  if (!std::filesystem::exists(path, ec)) return std::nullopt;
  try {
    Checkpoint saved = read_checkpoint(path);
    if (saved.method != identity.method || saved.seed != identity.seed ||
        saved.scene_toml != identity.scene_toml)
      return std::nullopt;
    return std::move(saved.state);
  } catch (const InputError&) {
    return std::nullopt;  // another build's, or damaged: not this run's state
  }
}

std::optional<nlohmann::json> read_json_file(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return std::nullopt;
  const nlohmann::json j = nlohmann::json::parse(in, nullptr, /*allow_exceptions=*/false);
  if (j.is_discarded() || !j.is_object()) return std::nullopt;
  return j;
}

}  // namespace

std::optional<BatchOutcome> finished_run(const BatchJob& job) {
  const auto run = read_json_file(job.dir / "run.json");
  if (!run) return std::nullopt;
  const auto report = read_json_file(job.dir / "report.json");
  if (!report) return std::nullopt;
  const auto same = [&](const char* key, const nlohmann::json& value) {
    return run->contains(key) && (*run)[key] == value;
  };
  const auto build_accepted = [&] {
    if (same("revision", std::string(git_revision()))) return true;
    for (const auto& other : job.reuse_builds)
      if (same("revision", other)) return true;
    return false;
  };
  if (!same("method", std::string(method_name(job.method))) || !same("seed", job.seed) ||
      !build_accepted() || !same("scene", scene_to_json(*job.scene)) || !run->contains("wall_s") ||
      !(*run)["wall_s"].is_number())
    return std::nullopt;
  BatchOutcome out;
  out.metrics = run_metrics(*report, &*run);
  out.wall_s = (*run)["wall_s"].get<double>();
  out.status = BatchOutcome::Status::Done;
  return out;
}

Metrics run_metrics(const nlohmann::json& report, const nlohmann::json* run, bool timing) {
  Metrics out;
  if (report.is_object()) {
    for (const auto& [key, value] : report.items()) {
      if (key == "seed") continue;
      flatten(value, key, out);
    }
  }
  if (run && run->is_object()) {
    for (const auto& [key, value] : run->items()) {
      if (key == "seed" || key == "scene") continue;
      // Wall and CPU seconds and rates per second depend on the machine and its load.
      if (!timing &&
          (ends_with(key, "wall_s") || ends_with(key, "cpu_s") || ends_with(key, "_per_s")))
        continue;
      flatten(value, "run." + key, out);
    }
  }
  return out;
}

unsigned batch_threads(std::size_t jobs, unsigned limit) {
  unsigned n = std::max(1u, std::thread::hardware_concurrency());
  if (limit > 0) n = std::min(n, limit);
  n = static_cast<unsigned>(std::min<std::size_t>(n, std::max<std::size_t>(jobs, 1)));
  return std::max(1u, n);
}

std::vector<BatchOutcome> run_batch(const std::vector<BatchJob>& jobs, unsigned threads, bool quiet,
                                    unsigned cores_given) {
  std::vector<BatchOutcome> outcomes(jobs.size());
  std::size_t groups = 0;
  for (const auto& job : jobs) groups = std::max(groups, job.group + 1);
  std::vector<std::atomic<bool>> skipped(groups);
  for (auto& s : skipped) s = false;
  std::vector<std::string> skip_message(groups);
  std::atomic<std::size_t> next{0};
  std::size_t finished = 0;
  std::mutex mutex;  // guards skip_message, finished, error and stderr
  std::exception_ptr error;
  const unsigned cores =
      cores_given > 0 ? cores_given : std::max(1u, std::thread::hardware_concurrency());
  const int omp_threads = static_cast<int>(std::max(1u, cores / std::max(1u, threads)));

  const auto worker = [&] {
    // Each std::thread has its own OpenMP ICVs: shrink this thread's teams so that the
    // workers together use the cores once.
    if (threads > 1 || cores_given > 0) omp_set_num_threads(omp_threads);
    for (;;) {
      const std::size_t i = next.fetch_add(1);
      if (i >= jobs.size()) return;
      const BatchJob& job = jobs[i];
      BatchOutcome& out = outcomes[i];
      if (skipped[job.group]) {
        std::lock_guard lock(mutex);
        out.status = BatchOutcome::Status::Skipped;
        out.message = skip_message[job.group];
        continue;
      }
      if (job.resume) {
        if (auto done = finished_run(job)) {
          std::lock_guard lock(mutex);
          out = std::move(*done);
          ++finished;
          if (!quiet)
            std::cerr << "[" << finished << "/" << jobs.size() << "] " << job.label << " (seed "
                      << job.seed << "): finished earlier, reused from " << job.dir.string()
                      << "\n";
          continue;
        }
      }
      try {
        SilentProgress progress;
        RunOptions options;
        std::string saved;  // the bytes options.resume_state views
        std::optional<RunCheckpoints> checkpoints;
        if (!job.resume_command.empty()) {
          Checkpoint identity;
          identity.method = std::string(method_name(job.method));
          identity.seed = job.seed;
          identity.scene_toml = scene_to_toml(*job.scene);
          if (job.resume) {
            if (auto state = saved_state(job, identity)) {
              saved = std::move(*state);
              options.resume_state = saved;
              if (!quiet) {
                std::lock_guard lock(mutex);
                std::cerr << job.label << " (seed " << job.seed << "): continuing from "
                          << (job.dir / checkpoint_file_name).string() << "\n";
              }
            }
          }
          checkpoints.emplace(job.dir, std::move(identity), job.checkpoint_every_s,
                              job.resume_command);
          options.checkpoint = &*checkpoints;
        }
        const RunOutcome r =
            run_and_analyze(*job.scene, job.method, job.seed, progress, job.dir, options);
        // The run is whole: its checkpoint would only resume what is done.
        if (checkpoints) {
          std::error_code ignored;
          std::filesystem::remove(checkpoints->path(), ignored);
        }
        out.metrics = run_metrics(r.report, &r.run);
        out.wall_s = r.result.info.wall_s;
        out.status = BatchOutcome::Status::Done;
      } catch (const InputError& e) {
        out.status = BatchOutcome::Status::Skipped;
        out.message = e.what();
        std::lock_guard lock(mutex);
        if (!skipped[job.group].exchange(true)) {
          skip_message[job.group] = e.what();
          if (!quiet) {
            std::cerr << "skipping " << method_name(job.method) << " [" << job.label
                      << "]: " << e.what() << "\n";
          }
        }
        continue;
      } catch (const RunError& e) {
        out.status = BatchOutcome::Status::Failed;
        out.message = e.what();
      } catch (...) {
        // Anything else is a bug or out of memory: stop taking jobs and rethrow it on the
        // calling thread, where main reports it.
        std::lock_guard lock(mutex);
        if (!error) error = std::current_exception();
        next = jobs.size();
        return;
      }
      std::lock_guard lock(mutex);
      ++finished;
      if (!quiet) {
        if (out.status == BatchOutcome::Status::Done) {
          std::ostringstream line;
          line << "[" << finished << "/" << jobs.size() << "] " << job.label << " (seed "
               << job.seed << "): " << stats::format_short(out.wall_s) << " s";
          if (const auto phi = out.metrics.find("packing_fraction.sensor");
              phi != out.metrics.end()) {
            line << ", sensor phi " << stats::format_short(phi->second);
          }
          std::cerr << line.str() << " -> " << job.dir.string() << "\n";
        } else {
          std::cerr << "[" << finished << "/" << jobs.size() << "] " << job.label << " (seed "
                    << job.seed << ") failed: " << out.message << "\n";
        }
      }
    }
  };
  if (threads <= 1) {
    worker();
  } else {
    std::vector<std::thread> pool;
    for (unsigned t = 0; t < threads; ++t) pool.emplace_back(worker);
    for (auto& t : pool) t.join();
  }
  if (error) std::rethrow_exception(error);
  // A group is skipped as a whole, also the runs that finished before its first skip, so
  // that what is reported never depends on which thread got there first.
  for (std::size_t i = 0; i < jobs.size(); ++i) {
    if (skipped[jobs[i].group]) {
      outcomes[i] = BatchOutcome{};
      outcomes[i].message = skip_message[jobs[i].group];
    }
  }
  return outcomes;
}

bool prepare_batch_folder(const std::filesystem::path& out, bool overwrite,
                          const std::function<bool(const std::filesystem::path&)>& earlier,
                          const std::string& command) {
  namespace fs = std::filesystem;
  std::error_code ec;
  const bool existed = fs::exists(out, ec);
  if (existed && !fs::is_directory(out, ec))
    throw InputError(command + " --out " + out.string() + ": is a file, not a folder");
  if (existed && !fs::is_empty(out, ec)) {
    if (!overwrite) {
      throw InputError(command + " --out " + out.string() +
                       ": the folder is not empty (an earlier run's folders would be mixed "
                       "with this one's); choose another --out, or give --overwrite to replace "
                       "what an earlier " +
                       command + " wrote there");
    }
    for (const auto& entry : fs::directory_iterator(out)) {
      if (!earlier(entry.path().filename())) continue;
      fs::remove_all(entry.path(), ec);
      if (ec)
        throw InputError(command + " --out " + out.string() + ": cannot remove " +
                         entry.path().string() + ": " + ec.message());
    }
  }
  ensure_directory(out);
  return existed;
}

nlohmann::json summary_json(const stats::Summary& s) {
  if (s.n == 0) return nullptr;
  return {{"n", s.n},
          {"mean", s.mean},
          {"sd", s.sd},
          {"se", s.se},
          {"ci95", {s.ci_low, s.ci_high}},
          {"min", s.min},
          {"max", s.max},
          {"median", s.median}};
}

nlohmann::json p_json(const std::optional<double>& p) {
  if (!p) return nullptr;
  return *p;
}

std::vector<Method> parse_methods(const std::string& list) {
  std::vector<Method> methods;
  std::set<std::string> seen;
  std::stringstream ss(list);
  for (std::string name; std::getline(ss, name, ',');) {
    if (name.empty()) continue;
    if (!seen.insert(name).second)
      throw InputError("--methods " + list + ": '" + name + "' is listed twice");
    methods.push_back(parse_method(name));
  }
  if (methods.empty())
    throw InputError("--methods '" + list + "': name at least one of " +
                     names_of(beadpack::methods));
  return methods;
}

}  // namespace beadpack::app
