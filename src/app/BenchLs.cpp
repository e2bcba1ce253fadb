// Copyright (c) 2026 the beadpack authors
// SPDX-License-Identifier: MIT
// `beadpack bench ls`: the Lubachevsky–Stillinger packer from a random start at φ = 0.3 to
// jamming, periodic box, default growth rate, for N = 10^3, 10^4, 10^5 monodisperse and the
// 1:3 binary mixture with 25 vol% small (issue 5: ≥ 2.6e6 collisions/s mono, ≥ 1.3e6/s
// binary on one core, and collisions/s at 10^5 within 2× of 10^3). --quick: 10^3 only;
// --scene FILE: those scenes instead.
//
// Bounded time: a jam from φ = 0.3 takes ~2000 collisions per sphere, so the N = 10^5 cases
// (2·10^8 collisions, minutes of CPU) stop at a reduced pressure of `capped_pressure` and
// say so in the table ("p cap"): collisions/s is then measured over the fluid-to-glass part
// of the run, where the neighborhood renewals are relatively more frequent than at jamming.
// An N = 10^3 case stopped at the same pressure is run beside it, and the last line gives
// the like-for-like ratio of the two (the O(log N) target).
//
// Wall and CPU seconds are both shown: the machine is shared, so CPU seconds are the
// steadier figure; collisions/s is given for both. The last columns say where the time
// goes: events, neighborhood renewals and stale (invalidated) queue entries per collision,
// and the mean neighbor-list length at the end.
#include <chrono>
#include <ctime>
#include <iomanip>
#include <iostream>
#include <map>
#include <nlohmann/json.hpp>
#include <string>
#include <variant>
#include <vector>

#include "app/Bench.hpp"
#include "io/AtomicFile.hpp"
#include "packers/ls/Ls.hpp"
#include "scene/SceneFile.hpp"

namespace beadpack::app {

namespace {

struct Case {
  std::string name;
  Scene scene;
};

/// The reduced pressure at which the N = 10^5 cases stop (see the file comment).
constexpr double capped_pressure = 1.0e3;
constexpr std::size_t capped_from = 100000;

const char* mixture_name(bool binary) { return binary ? "binary 1:3" : "mono"; }

Scene periodic_scene(std::size_t count, bool binary) {
  Scene s;
  s.name = binary ? "ls-bench-binary-1to3" : "ls-bench-mono";
  s.container = Container::box(Vec3(0.1, 0.1, 0.1), {true, true, true});
  if (binary) {
    s.species = {{"L", 1660.0, SizeDistribution::fixed(3.0e-3)},
                 {"S", 1660.0, SizeDistribution::fixed(1.0e-3)}};
    s.composition.volume_fractions = {0.75, 0.25};
  } else {
    s.species = {{"A", 1660.0, SizeDistribution::fixed(2.0e-3)}};
    s.composition.volume_fractions = {1.0};
  }
  s.composition.count = count;
  s.ls.boundary = LsSettings::Boundary::Periodic;
  if (count >= capped_from) s.ls.max_pressure = capped_pressure;
  return s;
}

double figure(const RunInfo& info, const char* key) {
  const FigureValue* v = info.find(key);
  if (v == nullptr) return 0.0;
  if (const auto* d = std::get_if<double>(v)) return *d;
  if (const auto* i = std::get_if<std::int64_t>(v)) return static_cast<double>(*i);
  return 0.0;
}

}  // namespace

int bench_ls(const BenchOptions& options) {
  std::vector<Case> cases;
  if (!options.scenes.empty()) {
    for (const auto& file : options.scenes) cases.push_back({file, load_scene(file)});
  } else {
    const std::vector<std::size_t> sizes = options.quick
                                               ? std::vector<std::size_t>{1000}
                                               : std::vector<std::size_t>{1000, 10000, 100000};
    for (bool binary : {false, true}) {
      for (std::size_t n : sizes) {
        cases.push_back({std::string(mixture_name(binary)) + " N=" + std::to_string(n),
                         periodic_scene(n, binary)});
      }
      if (!options.quick) {
        // The like-for-like partner of the capped N = 10^5 case, for the O(log N) ratio.
        Scene capped = periodic_scene(1000, binary);
        capped.ls.max_pressure = capped_pressure;
        cases.push_back({std::string(mixture_name(binary)) + " N=1000 p cap", capped});
      }
    }
  }

  std::cout << "ls: random start at phi 0.3 to jamming, growth rate " << LsSettings{}.growth_rate
            << ", 1 thread";
  if (options.scenes.empty() && !options.quick) {
    std::cout << "; N >= " << capped_from << " stop at p = " << capped_pressure
              << " (bounded time)";
  }
  std::cout << "\n";
  std::cout << std::left << std::setw(24) << "case" << std::right << std::setw(11) << "collisions"
            << std::setw(9) << "wall s" << std::setw(9) << "cpu s" << std::setw(11) << "coll/s cpu"
            << std::setw(12) << "coll/s wall" << std::setw(8) << "phi" << std::setw(10) << "p"
            << std::setw(8) << "stop" << std::setw(8) << "ev/col" << std::setw(8) << "ren/col"
            << std::setw(8) << "stl/col" << std::setw(7) << "nbrs" << std::setw(9) << "grid/Mc"
            << "\n";
  nlohmann::json out = nlohmann::json::array();
  SilentProgress progress;
  std::map<std::string, double> rate_of;  // collisions per CPU second by case name
  for (const Case& c : cases) {
    const auto wall0 = std::chrono::steady_clock::now();
    const std::clock_t cpu0 = std::clock();
    const RunResult run = run_ls(c.scene, 1, progress);
    const double cpu = static_cast<double>(std::clock() - cpu0) / CLOCKS_PER_SEC;
    const double wall =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
    const double collisions = figure(run.info, "collisions");
    const double events = figure(run.info, "events");
    const double renewals = figure(run.info, "neighborhood_renewals");
    const double stale = figure(run.info, "stale_events");
    const FigureValue* by = run.info.find("stopped_by");
    const std::string stopped =
        by && std::holds_alternative<std::string>(*by) ? std::get<std::string>(*by) : "?";
    const std::string stop_short = stopped == "pressure"
                                       ? (c.scene.ls.max_pressure < 1e12 ? "p cap" : "p")
                                   : stopped == "collision_rate" ? "rate"
                                                                 : stopped;
    std::cout << std::left << std::setw(24) << c.name << std::right << std::setw(11)
              << std::setprecision(4) << collisions << std::fixed << std::setprecision(2)
              << std::setw(9) << wall << std::setw(9) << cpu << std::defaultfloat
              << std::setprecision(3) << std::setw(11) << collisions / cpu << std::setw(12)
              << collisions / wall << std::setprecision(4) << std::setw(8)
              << run.info.packing_fraction << std::setprecision(3) << std::setw(10)
              << figure(run.info, "final_pressure") << std::setw(8) << stop_short << std::fixed
              << std::setprecision(3) << std::setw(8) << events / collisions << std::setw(8)
              << renewals / collisions << std::setw(8) << stale / collisions << std::setprecision(1)
              << std::setw(7) << figure(run.info, "mean_neighbors") << std::setw(9)
              << 1e6 * figure(run.info, "grid_rebuilds") / collisions << std::defaultfloat << "\n";
    rate_of[c.name] = collisions / cpu;
    out.push_back({{"case", c.name},
                   {"particles", run.packing.size()},
                   {"collisions", collisions},
                   {"events", events},
                   {"neighborhood_renewals", renewals},
                   {"stale_events", stale},
                   {"grid_rebuilds", figure(run.info, "grid_rebuilds")},
                   {"wall_s", wall},
                   {"cpu_s", cpu},
                   {"collisions_per_cpu_s", collisions / cpu},
                   {"collisions_per_wall_s", collisions / wall},
                   {"events_per_cpu_s", events / cpu},
                   {"packing_fraction", run.info.packing_fraction},
                   {"final_pressure", figure(run.info, "final_pressure")},
                   {"stopped_by", stopped},
                   {"max_pressure", c.scene.ls.max_pressure},
                   {"mean_neighbors", figure(run.info, "mean_neighbors")}});
  }
  std::cout << "targets: >= 2.6e6 collisions/s mono, >= 1.3e6/s binary (one core); N=1e5 within 2x "
               "of N=1e3\n";
  if (options.scenes.empty() && !options.quick) {
    // Both to p = 10^3 (the N = 10^5 cases cannot go further in bounded time): the same
    // part of the compression, so the ratio shows the cost of size alone.
    std::cout << "N=1e3 over N=1e5 collisions/s, both stopped at p = " << capped_pressure << ":";
    for (const char* mix : {mixture_name(false), mixture_name(true)}) {
      const double small = rate_of[std::string(mix) + " N=1000 p cap"];
      const double large = rate_of[std::string(mix) + " N=100000"];
      std::cout << " " << mix << " " << std::setprecision(3) << (large > 0.0 ? small / large : 0.0);
    }
    std::cout << " (target <= 2)\n";
  }
  if (!options.out.empty()) write_file_atomic(options.out, out.dump(2) + "\n");
  return 0;
}

}  // namespace beadpack::app
