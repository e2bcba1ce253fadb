// Copyright (c) 2026 the beadpack authors
// SPDX-License-Identifier: MIT
//
// `beadpack bench dem`: pours each scene to rest and reports particle-steps/s and the time to
// settle; then, on the settled bed, times the force kernel specialised for fewer features
// (rolling off, friction off) at the same dt, showing what each feature costs. CPU seconds
// are reported beside wall seconds: on a shared machine the CPU figure is the one to compare.
#include <omp.h>

#include <chrono>
#include <ctime>
#include <filesystem>
#include <iomanip>
#include <iostream>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "app/Bench.hpp"
#include "app/TerminalProgress.hpp"
#include "core/Errors.hpp"
#include "io/AtomicFile.hpp"
#include "neighbors/NeighborList.hpp"
#include "packers/dem/Dem.hpp"
#include "packers/dem/DemModel.hpp"
#include "packers/dem/DemSolver.hpp"
#include "scene/SceneFile.hpp"

namespace beadpack::app {

namespace {

struct Timer {
  std::chrono::steady_clock::time_point wall = std::chrono::steady_clock::now();
  std::clock_t cpu = std::clock();
  double wall_s() const {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - wall).count();
  }
  double cpu_s() const { return static_cast<double>(std::clock() - cpu) / CLOCKS_PER_SEC; }
};

// The --quick scene: 250 paper beads in the 18 mm vessel (seconds, not minutes).
Scene quick_scene() {
  Scene s;
  s.name = "quick-mono-18mm-250";
  s.container = Container::cylinder(0.018, 0.035);
  Species L;
  L.name = "L";
  L.density = 1660.0;
  L.diameter = SizeDistribution::normal(2.25e-3, 0.11e-3, 2.0e-3, 2.5e-3);
  s.species.push_back(L);
  s.composition.volume_fractions = {1.0};
  s.composition.count = 250;
  Material m;
  m.youngs_modulus = 1.0e7;
  m.restitution = 0.5;
  m.friction = 0.3;
  m.wall_friction = 0.3;
  m.rolling_friction = 0.02;
  s.material = m;
  s.dem.dt_factor = 0.03;
  s.dem.skin = 0.2;
  return s;
}

struct Variant {
  std::string name;
  double friction_scale;  // 0 turns tangential springs off
  bool rolling;
};

// The DEM's skin for this bed: dem.skin smallest diameters, as run_dem sets it.
double bed_skin(const Scene& scene, const Packing& bed) {
  return scene.dem.skin * 2.0 * bed.min_radius();
}

// CPU seconds per particle-step of `steps` steps of the settled bed with `variant`'s physics.
double kernel_cost(const Scene& scene, const Packing& bed, double dt, const Variant& variant,
                   std::int64_t steps) {
  Material m = *scene.material;
  m.friction *= variant.friction_scale;
  m.wall_friction *= variant.friction_scale;
  if (!variant.rolling) m.rolling_friction = 0.0;
  dem::SolverConfig c;
  c.model = dem::make_contact_model(m, scene.species);
  c.container = scene.container;
  c.gravity = Vec3(0.0, 0.0, -scene.dem.gravity);
  c.dt = dt;
  c.skin = bed_skin(scene, bed);
  c.r_min = bed.min_radius();
  c.r_max = bed.max_radius();
  dem::DemSolver solver(c);
  solver.reserve(bed.size());
  for (std::size_t i = 0; i < bed.size(); ++i) {
    solver.add(bed.x[i], Vec3::Zero(), bed.r[i], scene.species[bed.species[i]].density,
               bed.species[i]);
  }
  solver.advance(10);  // first build and warm caches
  const Timer t;
  solver.advance(steps);
  return t.cpu_s() / (static_cast<double>(steps) * static_cast<double>(bed.size()));
}

// CPU seconds per sphere of one neighbor-list build of the settled bed at the run's skin: the
// price of each rebuild the pour triggers (a binary pour rebuilds every ~20 steps while its
// beads fall).
double neighbor_build_cost(const Scene& scene, const Packing& bed, int builds) {
  NeighborBuilder builder(Domain::of(scene.container), bed.min_radius(), bed.max_radius(),
                          bed_skin(scene, bed));
  NeighborList list;
  builder.build(bed.x, bed.r, NeighborList::Kind::Half, list);  // warm: memory grown once
  const Timer t;
  for (int b = 0; b < builds; ++b) builder.build(bed.x, bed.r, NeighborList::Kind::Half, list);
  return t.cpu_s() / (static_cast<double>(builds) * static_cast<double>(bed.size()));
}

}  // namespace

int bench_dem(const BenchOptions& options) {
  omp_set_num_threads(options.threads);
  std::vector<Scene> scenes;
  if (!options.scenes.empty()) {
    for (const auto& path : options.scenes) scenes.push_back(load_scene(path));
  } else if (options.quick) {
    scenes.push_back(quick_scene());
  } else {
    for (const char* name : {"paper-mono-18mm", "paper-mono-35mm", "paper-binary-35mm-25"}) {
      const std::filesystem::path path =
          std::filesystem::path("experiments/scenes") / (std::string(name) + ".toml");
      if (!std::filesystem::exists(path)) {
        throw InputError("bench dem: " + path.string() +
                         " not found: run from the project folder or pass --scene FILE");
      }
      scenes.push_back(load_scene(path));
    }
  }
  nlohmann::json out = nlohmann::json::array();
  std::cout << "dem benchmark, " << options.threads << " thread(s); CPU figures are per process\n";
  std::cout << std::left << std::setw(24) << "scene" << std::right << std::setw(8) << "beads"
            << std::setw(9) << "steps" << std::setw(10) << "dt_us" << std::setw(10) << "t_sim_s"
            << std::setw(9) << "wall_s" << std::setw(9) << "cpu_s" << std::setw(12) << "Mps/s_wall"
            << std::setw(12) << "Mps/s_cpu" << std::setw(8) << "phi"
            << "\n";
  for (const Scene& scene : scenes) {
    auto progress = make_progress(options.quiet);
    const Timer t;
    const RunResult r = run_dem(scene, 1, *progress);
    const double wall = t.wall_s();
    const double cpu = t.cpu_s();
    const auto steps = std::get<std::int64_t>(*r.info.find("steps"));
    const double dt = std::get<double>(*r.info.find("dt"));
    const double rate_wall = std::get<double>(*r.info.find("particle_steps_per_s"));
    const double particle_steps = rate_wall * r.info.wall_s;
    const double rate_cpu = particle_steps / cpu;
    std::cout << std::left << std::setw(24) << scene.name << std::right << std::setw(8)
              << r.packing.size() << std::setw(9) << steps << std::setw(10) << std::fixed
              << std::setprecision(2) << dt * 1e6 << std::setw(10) << std::setprecision(3)
              << static_cast<double>(steps) * dt << std::setw(9) << std::setprecision(1) << wall
              << std::setw(9) << cpu << std::setw(12) << std::setprecision(2) << rate_wall / 1e6
              << std::setw(12) << rate_cpu / 1e6 << std::setw(8) << std::setprecision(3)
              << r.info.packing_fraction << "\n";

    // Kernel cost on the settled bed: ~2e7 particle-steps per variant (5e6 with --quick).
    const double budget = options.quick ? 5e6 : 2e7;
    const auto kernel_steps = std::max<std::int64_t>(
        100, static_cast<std::int64_t>(budget / static_cast<double>(r.packing.size())));
    const std::vector<Variant> variants = {{"hertz+friction+rolling", 1.0, true},
                                           {"hertz+friction", 1.0, false},
                                           {"hertz only", 0.0, false}};
    nlohmann::json kernels = nlohmann::json::object();
    double base = 0.0;
    for (const Variant& v : variants) {
      if (v.rolling && scene.material->rolling_friction == 0.0) continue;
      const double cost = kernel_cost(scene, r.packing, dt, v, kernel_steps);
      if (base == 0.0) base = cost;
      std::cout << "    settled bed, " << std::left << std::setw(24) << v.name << std::right
                << std::setprecision(1) << std::setw(7) << cost * 1e9 << " ns/particle-step (cpu), "
                << std::setprecision(2) << 1e-6 / cost << " M/s, " << std::setprecision(3)
                << cost / base << " of the first\n";
      kernels[v.name] = {{"ns_per_particle_step_cpu", cost * 1e9}, {"relative", cost / base}};
    }
    // The builds of the pour at this cost, as a share of the run's CPU time (the pour's beads
    // are spread higher than the settled bed's, so this is an estimate).
    const int builds = options.quick ? 20 : 50;
    const double build_cost = neighbor_build_cost(scene, r.packing, builds);
    const auto rebuilds = std::get<std::int64_t>(*r.info.find("neighbor_rebuilds"));
    const double build_share =
        build_cost * static_cast<double>(r.packing.size()) * static_cast<double>(rebuilds) / cpu;
    std::cout << "    neighbor-list build of the settled bed " << std::setprecision(1)
              << build_cost * 1e9 << " ns/sphere (cpu); " << rebuilds
              << " rebuilds in the pour, about " << std::setprecision(0) << 100.0 * build_share
              << " % of its cpu\n";
    out.push_back({{"scene", scene.name},
                   {"threads", options.threads},
                   {"beads", r.packing.size()},
                   {"steps", steps},
                   {"dt", dt},
                   {"simulated_time", static_cast<double>(steps) * dt},
                   {"wall_s", wall},
                   {"cpu_s", cpu},
                   {"particle_steps_per_s_wall", rate_wall},
                   {"particle_steps_per_s_cpu", rate_cpu},
                   {"packing_fraction", r.info.packing_fraction},
                   {"kernel", kernels},
                   {"neighbor_build_ns_per_sphere_cpu", build_cost * 1e9},
                   {"neighbor_rebuilds", rebuilds},
                   {"neighbor_build_share_of_cpu", build_share}});
  }
  if (!options.out.empty()) write_file_atomic(options.out, out.dump(2) + "\n");
  return 0;
}

}  // namespace beadpack::app
