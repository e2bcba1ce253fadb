// Copyright (c) 2026 the beadpack authors
// SPDX-License-Identifier: MIT
#include "app/RunPipeline.hpp"

#include <omp.h>
#include <unistd.h>

#include <cmath>
#include <ctime>
#include <optional>

#include "core/Errors.hpp"
#include "core/Interrupt.hpp"
#include "core/Invariants.hpp"
#include "io/AtomicFile.hpp"
#include "io/PackingFile.hpp"
#include "io/Report.hpp"
#include "io/RunJson.hpp"
#include "packers/dem/DemModel.hpp"
#include "scene/Population.hpp"

namespace beadpack::app {

namespace {

/// Memory a bead takes at least, bytes: deposition, the leanest method, with its analysis,
/// peaked at 0.45 kB a bead more between 5,000 and 40,000 beads (/usr/bin/time, 2026-12-17);
/// dem and ls hold more per bead (velocities, contact histories, event calendars).
constexpr double least_bytes_per_bead = 400.0;

double physical_memory_bytes() {
  const long pages = ::sysconf(_SC_PHYS_PAGES);
  const long page = ::sysconf(_SC_PAGE_SIZE);
  return pages > 0 && page > 0 ? static_cast<double>(pages) * static_cast<double>(page) : 0.0;
}

// CPU seconds of this thread and of the OpenMP team it would start now. libgomp keeps a
// master thread's team threads alive between parallel regions, so the difference of two
// readings is the run's own CPU time even when a sweep runs several runs in one process
// (each on its own master thread, with its own team); the process's CPU clock would count
// the other runs too.
double team_cpu_seconds() {
  double total = 0.0;
#pragma omp parallel reduction(+ : total)
  {
    timespec t{};
    if (::clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t) == 0)
      total += static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
  }
  return total;
}

/// The longest a run may be planned to take, CPU seconds: a run estimated beyond a month of
/// this machine's CPU at its fastest is refused up front instead of left to run.
constexpr double longest_run_cpu_s = 30.0 * 86400.0;
/// dem's fastest rate, bead-steps per CPU second: `beadpack bench dem` measures 7.5e6 on one
/// loaded core of this machine (2026-12-17); 2e7 errs on the fast side, so what is refused
/// is surely out of reach.
constexpr double dem_bead_steps_per_cpu_s = 2e7;
/// ls's cost, CPU seconds a bead at growth rate 0.01, and how it grows as the rate falls:
/// speed-ls.toml on the 35 mm mono scene gives 6.4 s for 4,500 beads at 0.01 and 18.2 s at
/// 0.003 (experiments/README.md, study 8), cost ∝ rate^-0.87. Halved to err on the fast side.
constexpr double ls_cpu_s_per_bead = 0.7e-3;
constexpr double ls_rate_exponent = 0.87;

std::string days(double seconds) { return format_value(std::round(seconds / 8640.0) / 10.0); }

}  // namespace

void check_runnable(const Scene& scene, Method method, const RunOptions& options) {
  const std::size_t count = options.start ? options.start->get().size() : planned_count(scene);
  // A run that cannot fit this machine's memory would end in "out of memory" hours in.
  const double memory = physical_memory_bytes();
  const double needed = static_cast<double>(count) * least_bytes_per_bead;
  if (memory > 0.0 && needed > memory) {
    throw SceneError("composition.count", "= " + std::to_string(count) + " beads need at least " +
                                              format_value(std::round(needed / 1e8) / 10.0) +
                                              " GB (" + format_value(least_bytes_per_bead) +
                                              " bytes a bead), more than this machine's " +
                                              format_value(std::round(memory / 1e8) / 10.0) +
                                              " GB of memory; lower composition.count");
  }
  // Work that cannot finish: the estimate at the fastest this machine goes, before any step.
  if (method == Method::Dem && scene.material) {
    const dem::ContactModel model = dem::make_contact_model(*scene.material, scene.species);
    const dem::TimeStep ts = dem::derive_time_step(scene, model);
    const double steps = scene.dem.max_time / ts.dt;
    const double cpu = steps * static_cast<double>(count) / dem_bead_steps_per_cpu_s;
    if (cpu > longest_run_cpu_s) {
      throw SceneError("dem.max_time",
                       "= " + format_value(scene.dem.max_time) + " s at dt " + format_value(ts.dt) +
                           " s (dem.dt_factor " + format_value(scene.dem.dt_factor) + " of the " +
                           format_value(ts.contact_duration) + " s contact) allows " +
                           format_value(std::round(steps)) + " steps of " + std::to_string(count) +
                           " beads: up to " + days(cpu) +
                           " days of CPU even at 2e7 bead-steps a second; lower dem.max_time, "
                           "the stiffness (material.youngs_modulus or material.stiffness) or "
                           "the count, or raise dem.dt_factor");
    }
  }
  if (method == Method::Ls && !options.start) {
    const double cpu = ls_cpu_s_per_bead * static_cast<double>(count) *
                       std::pow(0.01 / scene.ls.growth_rate, ls_rate_exponent);
    if (cpu > longest_run_cpu_s) {
      throw SceneError("ls.growth_rate",
                       "= " + format_value(scene.ls.growth_rate) + " with " +
                           std::to_string(count) + " beads takes about " + days(cpu) +
                           " days of CPU (ls costs about 0.7 ms a bead at 0.01, growing as "
                           "rate^-0.87); raise ls.growth_rate or lower the count");
    }
  }
  // A periodic ls run packs in a box of its own choosing, every other run in the scene's
  // container.
  if (method == Method::Ls && scene.ls.boundary == LsSettings::Boundary::Periodic) return;
  check_fits(scene, count);
}

RunOutcome run_checked(const Scene& scene, Method method, std::uint64_t seed, Progress& progress,
                       const RunOptions& options) {
  check_runnable(scene, method, options);
  RunOutcome outcome;
  // A resumed run counts the CPU time of its own process only.
  const double cpu_start = team_cpu_seconds();
  {
    // With checkpoints, a signal while the packer runs only sets the flag: the packer saves
    // its state at its next chunk boundary and stops there (app/RunCheckpoints.hpp).
    std::optional<OutputGuard> save_on_interrupt;
    if (options.checkpoint) save_on_interrupt.emplace();
    outcome.result = run_method(method, scene, seed, progress, options);
  }
  const double cpu_s = team_cpu_seconds() - cpu_start;
  progress.finish();
  const Packing& packing = outcome.result.packing;
  // A packer that returns an invalid packing has failed, whatever it says of itself.
  if (const auto problems = packing_problems(packing); !problems.empty()) {
    throw RunError(std::string(method_name(method)) +
                   " produced an invalid packing: " + problems.front());
  }
  outcome.run = run_json(outcome.result.info, scene, seed, packing.size());
  // Speed against error is read on CPU time: wall time on a shared machine measures the load.
  outcome.run["cpu_s"] = cpu_s;
  return outcome;
}

RunOutcome run_and_analyze(const Scene& scene, Method method, std::uint64_t seed,
                           Progress& progress, const std::filesystem::path& out_dir,
                           const RunOptions& options) {
  RunOutcome outcome = run_checked(scene, method, seed, progress, options);
  const Packing& packing = outcome.result.packing;
  // The packer's work is kept when the bed is too shallow for the sensor (the scene's
  // estimate, check_fits, let it through): the report warns instead.
  outcome.report = analysis_report(packing, scene.analysis, seed, /*keep_shallow_bed=*/true);
  outcome.report["method"] = std::string(method_name(method));
  outcome.report["seed"] = seed;
  outcome.report["revision"] = outcome.run["revision"];
  outcome.report["scene_name"] = scene.name;
  if (!out_dir.empty()) {
    // Everything is computed before the first file is written, so a failed run leaves no
    // output. The files are written into a hidden sibling folder and moved into out_dir at
    // the end, run.json last (io/AtomicFile.hpp, StagedFolder): out_dir is complete or
    // absent, and a reused out_dir without run.json is an incomplete run. An error or an
    // interrupt before that removes the sibling folder.
    StagedFolder stage(out_dir);
    const auto packing_file = [&](const std::filesystem::path& path) {
      write_packing_file(path, packing);
    };
    stage.write("packing.csv", packing_file);
    stage.write("packing.vtk", packing_file);
    // The dump carries the box (periodic axes flagged pp): OVITO shows the periodic cell,
    // and an ls run continues in it with --from.
    stage.write("packing.dump", packing_file);
    stage.write("report.json", [&](const std::filesystem::path& path) {
      write_file_atomic(path, outcome.report.dump(2) + "\n");
    });
    stage.write("run.json", [&](const std::filesystem::path& path) {
      write_file_atomic(path, outcome.run.dump(2) + "\n");
    });
    stage.commit("run.json");
    // A signal that came while the files were moved ends the process when `stage` goes:
    // what it then says must be that the run was kept.
    if (interrupt_signal() != 0)
      set_interrupt_message("beadpack: interrupted; " + out_dir.string() + " is complete");
  }
  return outcome;
}

}  // namespace beadpack::app
