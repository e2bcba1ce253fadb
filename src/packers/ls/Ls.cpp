// Copyright (c) 2026 the beadpack authors
// SPDX-License-Identifier: MIT
//
// The ls packer: Lubachevsky–Stillinger compression of the scene's beads (Lubachevsky &
// Stillinger 1990, J. Stat. Phys. 60:561, doi:10.1007/BF01025983; Donev, Torquato &
// Stillinger 2005, J. Comput. Phys. 202:737 and 765; Skoge, Donev, Stillinger & Torquato
// 2006, Phys. Rev. E 74:041127, doi:10.1103/PhysRevE.74.041127).
//
// Growth rate. Diameters are d_i(t) = d̂_i·s(t) with d̂_i the drawn (nominal) diameters; the
// internal length unit is their mean d̄ and s grows linearly, ds/dt = γ = ls.growth_rate,
// time measured in d̄·√(m/kT) with kT = 1 and every bead of mass m = 1. So γ is the growth of
// a mean diameter per unit time in units where the thermal speed per component is 1 — the
// "expansion rate" of Skoge et al. (there dD/dt for D ≈ 1).
//
// Boundaries. `periodic`: a cubic periodic box whose side gives ls.initial_fraction at the
// nominal sizes (s = 1 at the start); the beads end larger than nominal (final_mean_diameter
// says by how much). `container`: the scene's vessel — its cylinder diameter (or box
// footprint) and a lid at the height where the nominal beads would fill it at
// jam_fraction_guess, so the beads jam close to their nominal size; the start has
// s = (initial_fraction / jam_fraction_guess)^(1/3).
//
// Start: random sequential placement at ls.initial_fraction (largest beads first) with
// Maxwell velocities at kT = 1, or a given packing (`--from`) whose radii are scaled down
// until nothing overlaps.
#include "packers/ls/Ls.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <numbers>
#include <numeric>
#include <optional>
#include <string>

#include "core/Errors.hpp"
#include "core/Invariants.hpp"
#include "core/Rng.hpp"
#include "core/StateBytes.hpp"
#include "neighbors/CellGrid.hpp"
#include "neighbors/NeighborList.hpp"
#include "neighbors/RandomPlacement.hpp"
#include "packers/ls/LsEngine.hpp"
#include "scene/Population.hpp"

namespace beadpack {

namespace {

/// Packing fraction at which a vessel's beads are expected to jam (LS in a vessel of 10–20
/// bead diameters: ≈ 0.64 in the bulk less the wall layer). Only sets the lid height.
constexpr double jam_fraction_guess = 0.62;
/// Placement attempts per bead before the random start gives up.
constexpr int max_placement_attempts = 200000;
/// A started packing's radii are scaled to this fraction of the largest overlap-free scale.
constexpr double start_clearance = 0.999;

struct Setup {
  LsState state;
  double unit = 1.0;  // d̄, m
  std::vector<std::uint16_t> species;
  std::vector<std::int64_t> ids;  // empty: 1..N
  // The start packing's species names, which its species indices refer to (a CSV file's
  // order of first appearance); empty: the scene's.
  std::vector<std::string> species_names;
  Container container;  // the output container, before its height is known
  bool periodic_box = false;
};

/// Random sequential placement of spheres of radii `r` (internal units) in `bounds`,
/// largest first. Stream Positions.
std::vector<Vec3> place_at_random(const LsBounds& bounds, const std::vector<double>& r,
                                  std::uint64_t seed, double initial_fraction) {
  const std::size_t n = r.size();
  std::vector<std::size_t> order(n);
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(),
                   [&](std::size_t a, std::size_t b) { return r[a] > r[b]; });
  const auto [lo, hi] = std::minmax_element(r.begin(), r.end());
  PlacementRegion region;
  region.box = bounds.domain();
  if (bounds.cylinder) region.cylinder_radius = bounds.cylinder_radius;
  CellGrid grid(region.box, *lo, *hi, 0.0);
  Rng rng = Rng::stream(seed, Stream::Positions);
  std::vector<Vec3> x(n, Vec3::Zero());
  for (std::size_t k : order) {
    const std::optional<Vec3> c =
        random_clear_centre(region, r[k], max_placement_attempts, rng, grid, x, r);
    if (!c) {
      throw InputError("ls.initial_fraction = " + format_value(initial_fraction) +
                       ": no room found for a bead after " +
                       std::to_string(max_placement_attempts) + " random attempts; lower it");
    }
    x[k] = *c;
    grid.insert(static_cast<std::uint32_t>(k), *c, r[k]);
  }
  return x;
}

Setup setup_from_scene(const Scene& scene, std::uint64_t seed) {
  const LsSettings& ls = scene.ls;
  const Population pop = draw_population(scene, seed, planned_count(scene));
  const std::size_t n = pop.size();
  Setup setup;
  setup.species = pop.species;
  setup.unit =
      std::accumulate(pop.diameter.begin(), pop.diameter.end(), 0.0) / static_cast<double>(n);
  std::vector<double> a(n);
  double solid = 0.0;  // nominal solid volume, d̄³
  for (std::size_t i = 0; i < n; ++i) {
    a[i] = pop.diameter[i] / setup.unit;
    solid += std::numbers::pi / 6.0 * a[i] * a[i] * a[i];
  }
  LsBounds& bounds = setup.state.bounds;
  double s0 = 1.0;
  if (ls.boundary == LsSettings::Boundary::Periodic) {
    const double side = std::cbrt(solid / ls.initial_fraction);
    bounds.lower = Vec3::Zero();
    bounds.upper = Vec3::Constant(side);
    bounds.periodic = {true, true, true};
    setup.periodic_box = true;
    setup.container = Container::box(Vec3::Constant(side * setup.unit), {true, true, true});
  } else {
    const Container& c = scene.container;
    double footprint = 0.0;
    if (c.is_cylinder()) {
      bounds.cylinder = true;
      bounds.cylinder_radius = c.radius() / setup.unit;
      bounds.periodic = {false, false, false};
      bounds.lower = Vec3(-bounds.cylinder_radius, -bounds.cylinder_radius, 0.0);
      bounds.upper = Vec3(bounds.cylinder_radius, bounds.cylinder_radius, 0.0);
      footprint = std::numbers::pi * bounds.cylinder_radius * bounds.cylinder_radius;
    } else {
      bounds.periodic = c.periodic;
      bounds.lower = Vec3::Zero();
      bounds.upper = Vec3(c.size.x() / setup.unit, c.size.y() / setup.unit, 0.0);
      footprint = bounds.upper.x() * bounds.upper.y();
    }
    const double height = solid / (jam_fraction_guess * footprint);
    // Beads jam under the lid: a lid above the vessel's top would leave them above it.
    if ((c.is_cylinder() || !c.periodic[2]) && height * setup.unit > c.top()) {
      const std::string key = c.is_cylinder() ? "container.height" : "container.size";
      throw InputError("composition.count = " + std::to_string(n) +
                       ": ls.boundary = container puts its lid where these beads fill the vessel "
                       "at packing fraction " +
                       format_value(jam_fraction_guess) + ", at " +
                       format_value(height * setup.unit) + " m, above its height of " +
                       format_value(c.top()) + " m (" + key +
                       "): lower composition.count or raise " + key);
    }
    bounds.upper.z() = height;
    s0 = std::cbrt(ls.initial_fraction / jam_fraction_guess);
    setup.container = c;
    const double amax = *std::max_element(a.begin(), a.end());
    const double lateral = c.is_cylinder() ? 2.0 * bounds.cylinder_radius
                                           : std::min(bounds.upper.x(), bounds.upper.y());
    // Two limits, each named by its own key: the vessel's width is the scene's, the lid's
    // height follows from the count (a few beads in a wide vessel put it far below a bead).
    const double two_largest = 2.0 * amax * setup.unit;
    if (lateral < 2.0 * amax) {
      const std::string key = c.is_cylinder() ? "container.diameter" : "container.size";
      throw InputError("ls.boundary = container: the vessel is " +
                       format_value(lateral * setup.unit) + " m wide (" + key +
                       "), narrower than two of the largest beads (" + format_value(two_largest) +
                       " m): widen it or use ls.boundary = periodic");
    }
    if (height < 2.0 * amax) {
      // The lid's height grows in proportion to the count (the same beads, more of them).
      const double needed = std::ceil(static_cast<double>(n) * 2.0 * amax / height);
      throw InputError("composition.count = " + std::to_string(n) +
                       ": ls.boundary = container puts its lid where these beads fill the vessel "
                       "at packing fraction " +
                       format_value(jam_fraction_guess) + ", at " +
                       format_value(height * setup.unit) +
                       " m, lower than two of the largest beads (" + format_value(two_largest) +
                       " m): raise composition.count to at least " + format_value(needed) +
                       " or use ls.boundary = periodic");
    }
  }
  std::vector<double> r(n);
  for (std::size_t i = 0; i < n; ++i) r[i] = 0.5 * a[i] * s0;
  const std::vector<Vec3> x = place_at_random(bounds, r, seed, ls.initial_fraction);
  setup.state.particles.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    setup.state.particles[i].x = x[i];
    setup.state.particles[i].a = a[i];
  }
  setup.state.scale = s0;
  return setup;
}

Setup setup_from_packing(const Scene& scene, const Packing& start) {
  const std::size_t n = start.size();
  if (n == 0) throw InputError("--from: the start packing has no spheres");
  check_packing(start, "--from packing");
  Setup setup;
  setup.species = start.species;
  setup.ids = start.id;
  setup.species_names = start.species_names;
  double sum = 0.0;
  for (double r : start.r) sum += 2.0 * r;
  setup.unit = sum / static_cast<double>(n);
  const Container& c = start.container;
  LsBounds& bounds = setup.state.bounds;
  const bool fully_periodic = !c.is_cylinder() && c.periodic[0] && c.periodic[1] && c.periodic[2];
  if (scene.ls.boundary == LsSettings::Boundary::Periodic && !fully_periodic) {
    throw InputError(
        "ls.boundary = periodic: the start packing's container is not a box periodic on all axes; "
        "use ls.boundary = container");
  }
  double top = 0.0;
  for (std::size_t i = 0; i < n; ++i) top = std::max(top, start.x[i].z() + start.r[i]);
  if (c.is_cylinder()) {
    bounds.cylinder = true;
    bounds.cylinder_radius = c.radius() / setup.unit;
    bounds.periodic = {false, false, false};
    bounds.lower = Vec3(-bounds.cylinder_radius, -bounds.cylinder_radius, 0.0);
    bounds.upper = Vec3(bounds.cylinder_radius, bounds.cylinder_radius, top / setup.unit);
  } else {
    bounds.periodic = c.periodic;
    bounds.lower = Vec3::Zero();
    bounds.upper = c.size / setup.unit;
    if (!c.periodic[2]) bounds.upper.z() = top / setup.unit;
  }
  setup.periodic_box = fully_periodic;
  setup.container = c;
  setup.state.particles.resize(n);
  std::vector<Vec3> x(n);
  std::vector<double> a(n);
  for (std::size_t i = 0; i < n; ++i) {
    x[i] = start.x[i] / setup.unit;
    a[i] = 2.0 * start.r[i] / setup.unit;
    setup.state.particles[i].x = x[i];
    setup.state.particles[i].a = a[i];
  }
  // The largest s at which nothing overlaps: over touching pairs and walls.
  const Domain domain = bounds.domain();
  std::vector<double> radius(n);
  for (std::size_t i = 0; i < n; ++i) radius[i] = 0.5 * a[i];
  const NeighborList list = build_neighbor_list(domain, x, radius, 0.0, NeighborList::Kind::Half);
  double s_free = 1.0;
  for (std::size_t i = 0; i < n; ++i) {
    for (std::uint32_t j : list.of(i)) {
      const double dist = domain.minimum_image(x[j] - x[i]).norm();
      s_free = std::min(s_free, dist / (0.5 * (a[i] + a[j])));
    }
    LsBounds& b = bounds;
    auto wall = [&](double distance) { s_free = std::min(s_free, distance / (0.5 * a[i])); };
    if (b.cylinder) wall(b.cylinder_radius - std::hypot(x[i].x(), x[i].y()));
    for (int ax = 0; ax < 3; ++ax) {
      const auto ua = static_cast<std::size_t>(ax);
      if (b.periodic[ua] || (b.cylinder && ax < 2)) continue;
      wall(x[i][ax] - b.lower[ax]);
      wall(b.upper[ax] - x[i][ax]);
    }
  }
  if (!(s_free > 1e-3)) {
    throw InputError(
        "--from packing: two spheres (or a sphere and a wall) nearly coincide; cannot scale the "
        "radii to clear them");
  }
  setup.state.scale = start_clearance * s_free;
  return setup;
}

/// Spreads the low 10 bits of `v` to every third bit (Morton code).
std::uint32_t spread_bits(std::uint32_t v) {
  v &= 0x3ffu;
  v = (v | (v << 16)) & 0x030000ffu;
  v = (v | (v << 8)) & 0x0300f00fu;
  v = (v | (v << 4)) & 0x030c30c3u;
  v = (v | (v << 2)) & 0x09249249u;
  return v;
}

/// The spheres in Morton (Z-curve) order of unit cells: neighbors then sit close in memory,
/// which keeps the event loop in cache at 10^5 spheres. order[k] is the sphere stored at k.
std::vector<std::size_t> spatial_order(const LsState& state) {
  const std::size_t n = state.particles.size();
  std::vector<std::uint32_t> key(n);
  const Vec3 lower = state.bounds.lower;
  const Vec3 length = state.bounds.length();
  for (std::size_t i = 0; i < n; ++i) {
    std::uint32_t code = 0;
    for (int a = 0; a < 3; ++a) {
      const double cells = std::min(1023.0, std::max(1.0, std::floor(length[a])));
      const double u = std::clamp((state.particles[i].x[a] - lower[a]) / length[a], 0.0, 1.0);
      code |= spread_bits(static_cast<std::uint32_t>(u * cells)) << a;
    }
    key[i] = code;
  }
  std::vector<std::size_t> order(n);
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(),
                   [&](std::size_t a, std::size_t b) { return key[a] < key[b]; });
  return order;
}

const char* stop_name(LsStop stop) {
  switch (stop) {
    case LsStop::Pressure:
      return "pressure";
    case LsStop::CollisionRate:
      return "collision_rate";
    case LsStop::Frozen:
      return "frozen";
    case LsStop::EventLimit:
      return "event_limit";
  }
  return "?";
}

// Re-sorts the spheres of `s` along the Z-curve; `order` follows them.
void sort_spatially(LsState& s, std::vector<std::size_t>& order) {
  const std::vector<std::size_t> by_cell = spatial_order(s);
  LargeArray<LsParticle> particles(s.particles.size());
  std::vector<std::size_t> composed(order.size());
  for (std::size_t k = 0; k < by_cell.size(); ++k) {
    particles[k] = s.particles[by_cell[k]];
    composed[k] = order[by_cell[k]];
  }
  s.particles.swap(particles);
  if (!s.neighborhoods.empty()) {
    LargeArray<LsNeighborhood> hoods(s.neighborhoods.size());
    for (std::size_t k = 0; k < by_cell.size(); ++k) hoods[k] = s.neighborhoods[by_cell[k]];
    s.neighborhoods.swap(hoods);
  }
  order.swap(composed);
}

// A fresh start: the spheres placed (or taken from `start`), Maxwell velocities, the
// spatial sort and the engine.
void start_engine(const Scene& scene, std::uint64_t seed, StartPacking start,
                  const LsControl& control, Setup& setup, std::optional<LsEngine>& engine,
                  std::vector<std::size_t>& order) {
  // The scene's ls settings were checked by validate() (scene/SceneValidation.cpp).
  setup = start ? setup_from_packing(scene, start->get()) : setup_from_scene(scene, seed);
  LsState& state = setup.state;
  const std::size_t n = state.particles.size();
  if (setup.periodic_box) {
    // Minimum images must be unique for every neighborhood pair up to the densest packing.
    const double amax = std::max_element(state.particles.begin(), state.particles.end(),
                                         [](const auto& p, const auto& q) { return p.a < q.a; })
                            ->a;
    double solid = 0.0;
    for (const auto& p : state.particles) solid += std::numbers::pi / 6.0 * p.a * p.a * p.a;
    const double s_max = std::cbrt(state.bounds.volume() / solid);  // φ = 1
    const double reach =
        4.0 * (1.0 + LsControl{}.neighborhood_margin) * 0.5 * amax * s_max;  // ≥ 2 (R_i + R_j)
    if (state.bounds.length().minCoeff() < reach) {
      throw InputError("ls.boundary = periodic: " + std::to_string(n) +
                       " beads make a box too small for the largest bead; raise composition.count");
    }
  }

  // Maxwell velocities at kT = 1, zero total momentum in a fully periodic box.
  state.rng = Rng::stream(seed, Stream::Velocities);
  Vec3 mean = Vec3::Zero();
  for (auto& p : state.particles) {
    p.v = Vec3(state.rng.normal(), state.rng.normal(), state.rng.normal());
    mean += p.v;
  }
  mean /= static_cast<double>(n);
  if (!setup.periodic_box) mean.setZero();
  double kinetic = 0.0;
  for (auto& p : state.particles) {
    p.v -= mean;
    kinetic += 0.5 * p.v.squaredNorm();
  }
  state.kinetic_target = 1.5 * static_cast<double>(n);
  const double lambda = std::sqrt(state.kinetic_target / kinetic);
  for (auto& p : state.particles) p.v *= lambda;
  state.growth_rate = scene.ls.growth_rate;
  order.resize(n);
  std::iota(order.begin(), order.end(), 0);
  sort_spatially(state, order);
  engine.emplace(std::move(state), control);
}

// "lsl" and the layout's number of what the loop keeps besides the engine (bumped whenever it
// changes): a state of another packer is refused at its first word.
constexpr std::uint32_t loop_layout = 0x6c736c02;

// What the loop keeps besides the engine, for a checkpoint.
void save_loop(StateWriter& w, const Setup& setup, const std::vector<std::size_t>& order,
               double next_sort) {
  w.put(loop_layout);
  w.put(setup.unit);
  w.put_vector(setup.species);
  w.put_vector(setup.ids);
  w.put(static_cast<std::uint64_t>(setup.species_names.size()));
  for (const std::string& name : setup.species_names) w.put_string(name);
  w.put(setup.container);
  w.put(setup.periodic_box);
  w.put_vector(order);
  w.put(next_sort);
}

void load_loop(StateReader& r, Setup& setup, std::vector<std::size_t>& order, double& next_sort) {
  if (r.get<std::uint32_t>() != loop_layout) r.fail();
  r.get(setup.unit);
  r.get_vector(setup.species);
  r.get_vector(setup.ids);
  const auto names = r.get<std::uint64_t>();
  // Each name holds at least its length: a count beyond that is a damaged state.
  if (names > r.remaining() / sizeof(std::uint64_t)) r.fail();
  setup.species_names.resize(names);
  for (std::string& name : setup.species_names) name = r.get_string();
  r.get(setup.container);
  r.get(setup.periodic_box);
  r.get_vector(order);
  r.get(next_sort);
  std::vector<bool> seen(order.size(), false);
  for (const std::size_t i : order) {
    if (i >= order.size() || seen[i]) r.fail();
    seen[i] = true;
  }
  if (!setup.ids.empty() && setup.ids.size() != order.size()) r.fail();
}
}  // namespace

RunResult run_ls(const Scene& scene, std::uint64_t seed, Progress& progress, StartPacking start) {
  RunOptions options;
  options.start = start;
  return run_ls(scene, seed, progress, options);
}

RunResult run_ls(const Scene& scene, std::uint64_t seed, Progress& progress,
                 const RunOptions& options) {
  using Clock = std::chrono::steady_clock;
  const auto t0 = Clock::now();
  const StartPacking start = options.start;
  LsControl control;
  control.max_pressure = scene.ls.max_pressure;
  control.max_collision_rate = scene.ls.max_collision_rate;
  // Events in chunks; progress at most four times per wall second. While the fluid still
  // flows, the spheres are re-sorted along the Z-curve every 0.05 of φ (a new engine from the
  // plain-data state), so that neighbors stay close in memory as they diffuse.
  constexpr std::int64_t chunk = 1 << 16;
  constexpr double resort_step = 0.05;
  Setup setup;
  std::optional<LsEngine> engine;
  std::vector<std::size_t> order;  // order[k]: the sphere (population index) stored at k
  double next_sort = 0.0;
  if (!options.resume_state.empty()) {
    StateReader saved(options.resume_state, "ls state");
    load_loop(saved, setup, order, next_sort);
    engine.emplace(saved, control);
    saved.expect_end();
    if (order.size() != engine->state().particles.size() || setup.species.size() != order.size())
      saved.fail();
  } else {
    start_engine(scene, seed, start, control, setup, engine, order);
    next_sort = engine->packing_fraction() + resort_step;
  }
  const std::size_t n = order.size();
  // The events a run takes, for its ETA: about 2,150 a sphere at ls.growth_rate 0.01, rising
  // as rate^-0.935 (fit to the speed-ls sweep's runs, rates 0.003-0.1, 4,500 spheres:
  // 260, 777, 2,153 and 6,882 events a sphere). An estimate: past it no ETA is shown.
  const double expected_events =
      2150.0 * std::pow(0.01 / scene.ls.growth_rate, 0.935) * static_cast<double>(n);
  auto last_report = t0;
  LsStop stop = LsStop::EventLimit;
  for (;;) {
    // Between chunks: a point where the loop's state is whole.
    if (options.checkpoint && options.checkpoint->due()) {
      StateWriter w;
      save_loop(w, setup, order, next_sort);
      engine->save(w);
      options.checkpoint->save(w.take());
    }
    if ((stop = engine->run(chunk)) != LsStop::EventLimit) break;
    const double phi = engine->packing_fraction();
    if (phi >= next_sort && n >= 4096) {
      LsState s = engine->snapshot();
      sort_spatially(s, order);
      engine.emplace(std::move(s), control);
      next_sort = phi + resort_step;
    }
    const auto now = Clock::now();
    if (now - last_report > std::chrono::milliseconds(250)) {
      last_report = now;
      const double wall = std::chrono::duration<double>(now - t0).count();
      ProgressState ps;
      ps.phase = "compressing";
      ps.done = static_cast<double>(engine->state().events);
      ps.unit = "events";
      ps.rate = ps.done / std::max(wall, 1e-9);
      ps.rate_unit = "events/s";
      if (ps.done < expected_events && ps.rate > 0.0)
        ps.eta_s = (expected_events - ps.done) / ps.rate;
      progress.update(ps);
    }
  }
  progress.finish();

  const LsState final_state = engine->snapshot();
  const double s_final = final_state.scale_at(final_state.time);

  RunResult result;
  Packing& out = result.packing;
  out.container = setup.container;
  if (!setup.periodic_box) {
    if (out.container.is_cylinder()) {
      out.container.height = final_state.bounds.upper.z() * setup.unit;
    } else if (!out.container.periodic[2]) {
      out.container.size.z() = final_state.bounds.upper.z() * setup.unit;
    }
  }
  out.species_names.reserve(scene.species.size());
  for (const auto& sp : scene.species) out.species_names.push_back(sp.name);
  if (!setup.species_names.empty()) out.species_names = setup.species_names;
  out.reserve(n);
  const Domain domain = final_state.bounds.domain();
  double diameter_sum = 0.0;
  std::vector<std::size_t> slot(n);  // where sphere i (in population order) is stored
  for (std::size_t k = 0; k < n; ++k) slot[order[k]] = k;
  for (std::size_t i = 0; i < n; ++i) {
    const LsParticle& p = final_state.particles[slot[i]];
    const Vec3 x = domain.wrap(p.x);
    const double d = p.a * s_final * setup.unit;
    diameter_sum += d;
    out.add(x * setup.unit, 0.5 * d, setup.species[i]);
    if (!setup.ids.empty()) out.id.back() = setup.ids[i];
  }

  RunInfo& info = result.info;
  info.method = "ls";
  info.wall_s = std::chrono::duration<double>(Clock::now() - t0).count();
  info.packing_fraction = engine->packing_fraction();
  // Jammed under the lid (or in the periodic box): the solid over the whole container.
  info.set("packing_fraction_kind", std::string("container"));
  info.max_overlap_rel = max_overlap_rel(out);
  info.particles_lost = 0;
  info.set("events", static_cast<std::int64_t>(final_state.events));
  info.set("collisions", static_cast<std::int64_t>(final_state.collisions));
  info.set("wall_collisions", static_cast<std::int64_t>(final_state.wall_collisions));
  info.set("neighborhood_renewals", static_cast<std::int64_t>(final_state.exits));
  info.set("events_per_s", static_cast<double>(final_state.events) / std::max(info.wall_s, 1e-9));
  info.set("collisions_per_s",
           static_cast<double>(final_state.collisions) / std::max(info.wall_s, 1e-9));
  info.set("final_pressure", final_state.pressure);
  info.set("final_collision_rate", final_state.collision_rate);
  info.set("stopped_by", std::string(stop_name(stop)));
  info.set("max_overlap_rel", info.max_overlap_rel);
  info.set("max_collision_overlap_rel",
           std::max(final_state.max_overlap_rel, final_state.max_wall_overlap_rel));
  info.set("final_mean_diameter", diameter_sum / static_cast<double>(n));
  info.set("growth_rate", final_state.growth_rate);
  info.set("simulated_time", final_state.elapsed + final_state.time);
  info.set("rescales", static_cast<std::int64_t>(final_state.rescales));
  info.set("grid_rebuilds", static_cast<std::int64_t>(final_state.grid_rebuilds));
  info.set("stale_events", static_cast<std::int64_t>(final_state.stale));
  info.set("mean_neighbors", engine->mean_neighbors());
  // The British spellings of these two keys, as run.json had them before one spelling was
  // chosen for names and keys (issue 13): kept for release 0.1 so that readers of older keys
  // go on working; to be dropped in 0.2.
  info.set("neighbourhood_renewals", static_cast<std::int64_t>(final_state.exits));
  info.set("mean_neighbours", engine->mean_neighbors());
  return result;
}

}  // namespace beadpack
