// Copyright (c) 2026 the beadpack authors
// SPDX-License-Identifier: MIT
//
// The dem packer: pours the scene's beads into the vessel in layers and lets them settle
// under gravity with the soft-sphere DEM of DemSolver (the paper's section 3: Kennedy et al.,
// spring–dashpot–slider contacts, rolling friction after Zhou et al. 2002,
// doi:10.1016/S0032-5910(01)00520-4, half-step leap-frog, zoning + neighbor lists).
#include "packers/dem/Dem.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <string>

#include "core/Errors.hpp"
#include "geometry/PackingFractions.hpp"
#include "packers/dem/DemCheckpoint.hpp"
#include "packers/dem/DemModel.hpp"
#include "packers/dem/DemSolver.hpp"
#include "packers/dem/Insertion.hpp"
#include "packers/dem/Settle.hpp"
#include "scene/EnumNames.hpp"
#include "scene/Population.hpp"

namespace beadpack {

namespace {

using Clock = std::chrono::steady_clock;

double seconds_since(Clock::time_point t0) {
  return std::chrono::duration<double>(Clock::now() - t0).count();
}

// A bead's centre outside the vessel: through a wall, or thrown far above the insertion slab.
bool outside(const Container& c, const Vec3& x, double ceiling) {
  if (!x.allFinite() || x.z() < 0.0 || x.z() > ceiling) return true;
  if (c.is_cylinder()) return x.x() * x.x() + x.y() * x.y() > c.radius() * c.radius();
  for (int a = 0; a < 2; ++a) {
    if (!c.periodic[static_cast<std::size_t>(a)] && (x[a] < 0.0 || x[a] > c.size[a])) return true;
  }
  return false;
}

/// A bed whose translational kinetic energy exceeds this many times what the fall from the
/// insertion slab can give its beads (Σ ½ m v_impact²) is creating energy: only an unstable
/// integration does that (gravity and static walls conserve energy, contacts dissipate it).
/// 10 stays far above the few per cent a stable leap-frog's half-step velocities stray by,
/// and an unstable run's energy grows exponentially, so it is reached within a few chunks.
constexpr double energy_growth_limit = 10.0;

// The end of a run that blew up or lost a bead, naming the step, the bead and the cause; when
// dt was let past the stable limit (dem.allow_unstable = true) that is named as the cause.
[[noreturn]] void fail_unstable(std::size_t bead, const std::string& what, const dem::Clock& clock,
                                const DemSettings& settings, double stable_factor) {
  std::string message = "dem: at step " + std::to_string(clock.steps) +
                        " (t = " + format_value(clock.time) + " s) bead " +
                        std::to_string(bead + 1) + " " + what + "; ";
  if (settings.dt_factor > stable_factor) {
    message += "dem.dt_factor = " + format_value(settings.dt_factor) +
               " is above the stable limit " + format_value(stable_factor) +
               " (let through by dem.allow_unstable = true): the integration blew up; use "
               "dem.dt_factor <= " +
               format_value(stable_factor);
  } else {
    message +=
        "dem.dt_factor = " + format_value(settings.dt_factor) + " may be too large for this scene";
  }
  throw RunError(message);
}

// The method's own packing fraction is the global one (the paper's: solid volume over the
// vessel up to the mean top of the top layer), with the one definition in geometry/.
double own_packing_fraction(const Packing& p) {
  if (p.size() == 0) return 0.0;
  return p.solid_volume() / p.container.volume_below(fill_height(p));
}

}  // namespace

RunResult run_dem(const Scene& scene, std::uint64_t seed, Progress& progress,
                  const RunOptions& options) {
  const auto t0 = Clock::now();
  dem::check_scene_for_dem(scene);
  const dem::ContactModel model = dem::make_contact_model(*scene.material, scene.species);
  const dem::TimeStep ts = dem::derive_time_step(scene, model);
  const std::size_t count = planned_count(scene);
  const Population population = draw_population(scene, seed, count);
  const auto [d_lo, d_hi] =
      std::minmax_element(population.diameter.begin(), population.diameter.end());

  dem::SolverConfig config;
  config.model = model;
  config.container = scene.container;
  config.gravity = Vec3(0.0, 0.0, -scene.dem.gravity);
  config.dt = ts.dt;
  config.skin = scene.dem.skin * (*d_lo);
  config.r_min = 0.5 * (*d_lo);
  config.r_max = 0.5 * (*d_hi);
  dem::DemSolver solver(config);
  solver.reserve(count);
  dem::LayerInserter inserter(scene, seed, population);
  dem::DemState& state = solver.state();

  const DemSettings& settings = scene.dem;
  // The vessel is open at the top: a bead may be thrown above it and falls back. A light bead
  // struck by a heavy one leaves at up to (1 + e) ≤ 2 times the impact speed (Newton's rule
  // of restitution), rising (2 v)² / 2g above the top; nine fall heights, (3 v)² / 2g, leave
  // room for a chain of kicks (size ratio 10 throws S beads that high). Higher is a runaway
  // bead, which the energy check below names first in an unstable run.
  const double throw_height = 9.0 * ts.impact_speed * ts.impact_speed / (2.0 * settings.gravity);
  const double ceiling = scene.container.top() + 2.0 * scene.largest_diameter() + throw_height;
  const std::int64_t chunk = dem::settle_check_steps(settings, ts.dt);
  const double chunk_time = static_cast<double>(chunk) * ts.dt;

  dem::DemLoopState loop;
  double& particle_steps = loop.particle_steps;
  std::int64_t& rebuilds = loop.rebuilds;
  double& stalled = loop.stalled;
  double settle_time = -1.0;
  dem::SettleCheck settle(settings);
  settle.reserve(count);
  double rule_speed = 0.0;
  auto last_report = Clock::now();
  if (!options.resume_state.empty()) {
    loop = dem::load_dem_state(options.resume_state, "dem state", solver, count);
  } else if (inserter.insert_layer(solver, state.insertion) == 0) {
    throw RunError("dem: no bead fits into the insertion slab of the vessel");
  }
  for (;;) {
    // A chunk boundary: the state is complete here (io/Checkpoint.hpp).
    if (options.checkpoint && options.checkpoint->due())
      options.checkpoint->save(dem::save_dem_state(solver, loop));
    solver.advance(chunk);
    particle_steps += static_cast<double>(chunk) * static_cast<double>(state.particles.size());
    const dem::StepFigures figures = solver.take_step_figures();
    rebuilds += figures.rebuilds;
    const dem::Particles& p = state.particles;
    // Once a chunk, reading the state only: a stable run's trajectory is untouched.
    double kinetic = 0.0;
    double fall_energy = 0.0;
    std::size_t hottest = 0;
    double hottest_energy = 0.0;
    for (std::size_t i = 0; i < p.size(); ++i) {
      if (!p.x[i].allFinite() || !p.v[i].allFinite()) {
        fail_unstable(i, "has a non-finite position or velocity", state.clock, settings,
                      ts.stable_factor);
      }
      if (outside(scene.container, p.x[i], ceiling)) {
        fail_unstable(i, "left the vessel (z = " + format_value(p.x[i].z()) + " m)", state.clock,
                      settings, ts.stable_factor);
      }
      const double half_mass = 0.5 / p.inv_mass[i];
      const double energy = half_mass * p.v[i].squaredNorm();
      kinetic += energy;
      fall_energy += half_mass * ts.impact_speed * ts.impact_speed;
      if (energy > hottest_energy) {
        hottest_energy = energy;
        hottest = i;
      }
    }
    if (kinetic > energy_growth_limit * fall_energy) {
      fail_unstable(hottest,
                    "is the fastest (" + format_value(p.v[hottest].norm()) +
                        " m/s) of a bed whose kinetic energy, " + format_value(kinetic) +
                        " J, is more than " + format_value(energy_growth_limit) +
                        " times what falling into the vessel gives it (" +
                        format_value(fall_energy) + " J): energy grows",
                    state.clock, settings, ts.stable_factor);
    }
    rule_speed = settle.rule_speed(p.v.data(), p.inv_mass.data(), p.size(), figures.max_speed);
    const bool calm = rule_speed < settings.settle_speed;
    if (!inserter.done(state.insertion)) {
      if (inserter.slab_clear(p)) {
        stalled = 0.0;
        if (inserter.insert_layer(solver, state.insertion) == 0) {
          throw RunError("dem: no bead fits into the insertion slab of the vessel");
        }
      } else if (calm) {
        stalled += chunk_time;
        if (stalled >= settings.settle_window) {
          throw RunError("dem: the bed has reached the insertion slab (z > " +
                         format_value(inserter.slab_bottom()) + " m) with " +
                         std::to_string(state.insertion.next) + " of " + std::to_string(count) +
                         " beads in: container.height is too small for this count");
        }
      }
    } else {
      state.calm_time = calm ? state.calm_time + chunk_time : 0.0;
      if (state.calm_time >= settings.settle_window) {
        settle_time = state.clock.time;
        break;
      }
    }
    if (state.clock.time >= settings.max_time) {
      throw RunError("dem: not settled after dem.max_time = " + format_value(settings.max_time) +
                     " s of simulated time (" + std::to_string(state.insertion.next) + " of " +
                     std::to_string(count) + " beads in, max speed " +
                     format_value(figures.max_speed) +
                     " m/s, dem.settle_speed = " + format_value(settings.settle_speed) + " m/s)");
    }
    if (std::chrono::duration<double>(Clock::now() - last_report).count() >= 0.25) {
      last_report = Clock::now();
      const double wall = seconds_since(t0);
      ProgressState ps;
      const bool inserting = !inserter.done(state.insertion);
      ps.phase = inserting ? "inserting" : "settling";
      ps.done = static_cast<double>(state.insertion.next);
      ps.total = static_cast<double>(count);
      ps.unit = "particles";
      ps.simulated_time = state.clock.time;
      ps.max_speed = figures.max_speed;
      ps.rate = particle_steps / wall;
      ps.rate_unit = "particle-steps/s";
      // While pouring: the wall time per bead so far, for the beads still to come; while
      // settling: the calm window still to run at the current simulated-time rate.
      ps.eta_s = inserting ? wall * (ps.total - ps.done) / std::max(1.0, ps.done)
                           : (settings.settle_window - state.calm_time) / (state.clock.time / wall);
      progress.update(ps);
    }
  }
  progress.finish();

  RunResult result;
  Packing& packing = result.packing;
  packing.container = scene.container;
  for (const auto& s : scene.species) packing.species_names.push_back(s.name);
  const dem::Particles& p = state.particles;
  packing.reserve(p.size());
  const Domain domain = Domain::of(scene.container);
  for (std::size_t i = 0; i < p.size(); ++i) packing.add(domain.wrap(p.x[i]), p.r[i], p.species[i]);

  RunInfo& info = result.info;
  info.method = "dem";
  info.wall_s = seconds_since(t0);
  info.packing_fraction = own_packing_fraction(packing);
  info.set("packing_fraction_kind", std::string("global"));
  const auto [max_rel, mean_rel] = solver.overlap_figures();
  info.max_overlap_rel = max_rel;
  info.particles_lost = 0;
  info.set("steps", state.clock.steps);
  info.set("dt", ts.dt);
  info.set("particle_steps_per_s", particle_steps / info.wall_s);
  info.set("max_overlap_rel", max_rel);
  info.set("mean_overlap_rel", mean_rel);
  info.set("kinetic_energy", solver.kinetic_energy());
  info.set("particles_lost", std::int64_t{0});
  info.set("simulated_time", state.clock.time);
  info.set("settle_time", settle_time);
  info.set("contact_duration", ts.contact_duration);
  info.set("contact_duration_pair", ts.limiting);
  info.set("impact_speed", ts.impact_speed);
  info.set("dt_factor_limit", ts.stable_factor);
  info.set("layers", static_cast<std::int64_t>(state.insertion.layer));
  info.set("neighbor_rebuilds", rebuilds);
  info.set("contacts", static_cast<std::int64_t>(solver.contact_count()));
  info.set("settle_rule", std::string(name_in(settle_rule_names, settings.settle_rule)));
  info.set("settle_rule_speed", rule_speed);
  info.set("rattlers_moving", static_cast<std::int64_t>(settle.moving(p.v.data(), p.size())));
  return result;
}

}  // namespace beadpack
