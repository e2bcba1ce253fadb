// Copyright (c) 2026 the beadpack authors
// SPDX-License-Identifier: MIT
// `beadpack bench deposition`: spheres placed per second by drop and roll at 10^4, 10^5 and
// 10^6 spheres, monodisperse and binary 1:3 (25 vol% small), and the cost growth
// time(10^6)/time(10^5) (linear cost: 10; the issue asks ≤ 12).
#include <algorithm>
#include <cmath>
#include <iomanip>
#include <iostream>
#include <nlohmann/json.hpp>
#include <numbers>
#include <string>
#include <vector>

#include "app/Bench.hpp"
#include "app/TerminalProgress.hpp"
#include "io/AtomicFile.hpp"
#include "packers/deposition/Deposition.hpp"
#include "scene/SceneFile.hpp"

namespace beadpack::app {

namespace {

constexpr double d_large = 2.25e-3;  // m, the paper's large bead

// A box periodic in x and y whose bed is about as tall as it is wide (so that growing N
// grows every dimension), beads of the paper's large size, and at 1:3 a quarter of the solid
// volume in beads of a third of that diameter.
Scene bench_scene(std::size_t count, bool binary) {
  Scene s;
  s.species.push_back({"L", 2160.0, SizeDistribution::fixed(d_large)});
  double mean_volume = std::numbers::pi / 6.0 * d_large * d_large * d_large;
  if (binary) {
    s.name = "bench-deposition-binary-1to3";
    s.species.push_back({"S", 2160.0, SizeDistribution::fixed(d_large / 3.0)});
    s.composition.volume_fractions = {0.75, 0.25};
    // 1 large per 9 small by number: mean bead volume (1 + 9/27)/10 of a large one.
    mean_volume *= (1.0 + 9.0 / 27.0) / 10.0;
  } else {
    s.name = "bench-deposition-mono";
    s.composition.volume_fractions = {1.0};
  }
  s.composition.count = count;
  const double bed = static_cast<double>(count) * mean_volume / 0.6;
  const double side = std::max(4.0 * d_large, std::cbrt(bed));
  s.container = Container::box(Vec3(side, side, 3.0 * side), {true, true, false});
  return s;
}

struct Row {
  std::string name;
  std::size_t spheres = 0;
  double seconds = 0.0;
  double per_s = 0.0;
  double per_cpu_s = 0.0;
  double cpu_seconds = 0.0;
  double phi = 0.0;
  std::int64_t unstable = 0;
  double max_overlap = 0.0;
};

Row run_one(const Scene& scene, bool quiet) {
  auto progress = make_progress(quiet);
  const RunResult r = run_deposition(scene, 1, *progress);
  Row row;
  row.name = scene.name;
  row.spheres = r.packing.size();
  const auto* rate = r.info.find("spheres_per_s");
  row.per_s = rate ? std::get<double>(*rate) : 0.0;
  row.seconds = row.per_s > 0.0 ? static_cast<double>(row.spheres) / row.per_s : r.info.wall_s;
  const auto* cpu_rate = r.info.find("spheres_per_cpu_s");
  row.per_cpu_s = cpu_rate ? std::get<double>(*cpu_rate) : 0.0;
  row.cpu_seconds = row.per_cpu_s > 0.0 ? static_cast<double>(row.spheres) / row.per_cpu_s : 0.0;
  row.phi = r.info.packing_fraction;
  const auto* unstable = r.info.find("unstable_count");
  row.unstable = unstable ? std::get<std::int64_t>(*unstable) : 0;
  row.max_overlap = r.info.max_overlap_rel;
  return row;
}

}  // namespace

int bench_deposition(const BenchOptions& options) {
  std::vector<Row> rows;
  const auto print = [](const Row& row) {
    std::cout << std::left << std::setw(32) << row.name << std::right << std::setw(9) << row.spheres
              << std::setw(10) << std::fixed << std::setprecision(2) << row.seconds << std::setw(12)
              << std::setprecision(0) << row.per_s << std::setw(10) << std::setprecision(2)
              << row.cpu_seconds << std::setw(12) << std::setprecision(0) << row.per_cpu_s
              << std::setw(9) << std::setprecision(4) << row.phi << std::setw(10) << row.unstable
              << std::setw(12) << std::scientific << std::setprecision(1) << row.max_overlap
              << std::defaultfloat << "\n";
  };
  std::cout << std::left << std::setw(32) << "deposition" << std::right << std::setw(9) << "spheres"
            << std::setw(10) << "seconds" << std::setw(12) << "spheres/s" << std::setw(10)
            << "cpu s" << std::setw(12) << "per cpu s" << std::setw(9) << "phi" << std::setw(10)
            << "unstable" << std::setw(12) << "overlap"
            << "\n";
  nlohmann::json out;
  if (!options.scenes.empty()) {
    for (const auto& file : options.scenes) {
      rows.push_back(run_one(load_scene(file), options.quiet));
      print(rows.back());
    }
  } else {
    const std::vector<std::size_t> sizes = options.quick
                                               ? std::vector<std::size_t>{10000}
                                               : std::vector<std::size_t>{10000, 100000, 1000000};
    for (bool binary : {false, true}) {
      double t5 = 0.0, t6 = 0.0, c5 = 0.0, c6 = 0.0;
      for (std::size_t n : sizes) {
        Scene scene = bench_scene(n, binary);
        scene.name += "-" + std::to_string(n);
        rows.push_back(run_one(scene, options.quiet));
        print(rows.back());
        if (n == 100000) {
          t5 = rows.back().seconds;
          c5 = rows.back().cpu_seconds;
        }
        if (n == 1000000) {
          t6 = rows.back().seconds;
          c6 = rows.back().cpu_seconds;
        }
      }
      if (t5 > 0.0 && t6 > 0.0) {
        const std::string key = binary ? "binary_time_ratio_1e6_1e5" : "mono_time_ratio_1e6_1e5";
        std::cout << "  time(1e6)/time(1e5) " << (binary ? "binary" : "mono") << ": " << std::fixed
                  << std::setprecision(2) << t6 / t5 << " wall, " << (c5 > 0.0 ? c6 / c5 : 0.0)
                  << " cpu" << std::defaultfloat << " (linear: 10; target <= 12)\n";
        out[key] = t6 / t5;
        out[key + "_cpu"] = c5 > 0.0 ? c6 / c5 : 0.0;
      }
    }
  }
  int code = 0;
  for (const auto& row : rows) {
    out["runs"].push_back({{"name", row.name},
                           {"spheres", row.spheres},
                           {"seconds", row.seconds},
                           {"spheres_per_s", row.per_s},
                           {"cpu_seconds", row.cpu_seconds},
                           {"spheres_per_cpu_s", row.per_cpu_s},
                           {"packing_fraction", row.phi},
                           {"unstable_count", row.unstable},
                           {"max_overlap_rel", row.max_overlap}});
    if (row.unstable != 0 || row.max_overlap > 1e-12) code = 1;  // a broken packing fails the bench
  }
  if (!options.out.empty()) write_file_atomic(options.out, out.dump(2) + "\n");
  return code;
}

}  // namespace beadpack::app
