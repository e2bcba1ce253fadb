// Copyright (c) 2026 the beadpack authors
// SPDX-License-Identifier: MIT
// report.json: the keys of DESIGN.md "report.json", filled from src/analysis's plain structs.
#include "io/Report.hpp"

#include <cmath>

#include "analysis/Analysis.hpp"
#include "analysis/SampleSummary.hpp"
#include "scene/EnumNames.hpp"

namespace beadpack {

namespace {
using nlohmann::json;

// NaN (no particle of a kind, say) becomes null rather than an invalid JSON number.
json number(double v) { return std::isfinite(v) ? json(v) : json(nullptr); }

// A series, its NaN entries null as single numbers are.
json numbers(const std::vector<double>& values) {
  json out = json::array();
  for (double v : values) out.push_back(number(v));
  return out;
}

json count_json(const CountStats& s) {
  return {{"mean", number(s.mean)}, {"sd", number(s.sd)}, {"n", s.n}, {"histogram", s.histogram}};
}

json coordination_json(const Coordination& c, const std::vector<std::string>& names) {
  json j;
  j["all"] = count_json(c.all);
  for (std::size_t a = 0; a < c.species; ++a)
    for (std::size_t b = 0; b < c.species; ++b) j[pair_name(names, a, b)] = count_json(c.of(a, b));
  return j;
}

json window_json(const WindowStats& w) {
  json quantiles;
  for (std::size_t q = 0; q < w.radius_quantiles.size(); ++q) {
    const auto percent = static_cast<int>(std::lround(100.0 * summary_quantile_levels[q]));
    quantiles[(percent < 10 ? "q0" : "q") + std::to_string(percent)] =
        number(w.radius_quantiles[q]);
  }
  return {{"fraction", number(w.fraction)},
          {"count", w.count},
          {"radius_mean", number(w.radius_mean)},
          {"radius_min", number(w.radius_min)},
          {"radius_max", number(w.radius_max)},
          {"radius_sd", number(w.radius_sd)},
          {"radius_quantiles", quantiles},
          {"model_bounds", {number(w.bound_min), number(w.bound_max)}}};
}

// Per pair, the mean and sd at each gap: one curve per pair, as a plot reads it.
json coordination_vs_gap_json(const CoordinationVsGap& c, const std::vector<std::string>& names) {
  json out;
  out["gaps"] = c.gaps;
  auto curve = [&](auto&& pick) {
    json mean = json::array();
    json sd = json::array();
    json n = json::array();
    for (const Coordination& at : c.coordination) {
      const CountStats& s = pick(at);
      mean.push_back(number(s.mean));
      sd.push_back(number(s.sd));
      n.push_back(s.n);
    }
    return json{{"mean", mean}, {"sd", sd}, {"n", n}};
  };
  out["all"] = curve([](const Coordination& at) -> const CountStats& { return at.all; });
  const std::size_t ns = c.coordination.empty() ? 0 : c.coordination.front().species;
  for (std::size_t a = 0; a < ns; ++a) {
    for (std::size_t b = 0; b < ns; ++b) {
      out[pair_name(names, a, b)] =
          curve([&](const Coordination& at) -> const CountStats& { return at.of(a, b); });
    }
  }
  return out;
}

json network_json(const NetworkStats& n) {
  json sizes = json::array();
  json counts = json::array();
  for (const auto& [size, clusters] : n.size_distribution) {
    sizes.push_back(size);
    counts.push_back(clusters);
  }
  return {
      {"nodes", n.nodes},           {"edges", n.edges},
      {"components", n.components}, {"largest_fraction", number(n.largest_fraction)},
      {"spans", n.spans},           {"size_distribution", {{"size", sizes}, {"clusters", counts}}}};
}

json region_json(const Region& g) {
  if (g.shape == Region::Shape::Cylinder) {
    return {{"shape", "cylinder"}, {"radius", g.radius}, {"z", {g.lower.z(), g.upper.z()}}};
  }
  return {{"shape", "box"},
          {"lower", {g.lower.x(), g.lower.y(), g.lower.z()}},
          {"upper", {g.upper.x(), g.upper.y(), g.upper.z()}},
          {"periodic", {g.open[0], g.open[1], g.open[2]}}};
}

json local_fraction_json(const LocalFractionStats& s) {
  return {{"n", s.n},
          {"mean", number(s.mean)},
          {"sd", number(s.sd)},
          {"q05", number(s.q05)},
          {"q25", number(s.q25)},
          {"q50", number(s.q50)},
          {"q75", number(s.q75)},
          {"q95", number(s.q95)},
          {"histogram", s.histogram}};
}

json tessellation_json(const Tessellation& t, const std::vector<std::string>& names) {
  json j;
  j["region"] = region_json(t.region);
  j["region_volume"] = t.region_volume;
  j["volume_sum"] = t.volume_sum;
  j["phi"] = number(t.solid_volume / t.volume_sum);
  j["cells"] = t.cells;
  j["wall_sides"] = t.wall_sides;
  j["histogram_width"] = Tessellation::histogram_width;
  j["all"] = local_fraction_json(t.all);
  for (std::size_t s = 0; s < t.species.size(); ++s)
    j[species_name(names, s)] = local_fraction_json(t.species[s]);
  j["profile"] = {{"z", t.profile.z},
                  {"phi", numbers(t.profile.phi)},
                  {"local_mean", numbers(t.profile.local_mean)},
                  {"cells", t.profile.cells},
                  {"bin_width", t.profile.bin_width}};
  return j;
}

json metal_json(const MetalDensity& m) {
  return {{"relative_density", number(m.relative_density)},
          {"uninfiltrated_fraction", number(m.uninfiltrated_fraction)},
          {"rings", m.rings},
          {"ring_volume", m.ring_volume},
          {"region_volume", m.region_volume},
          {"capillary_radius", m.capillary_radius}};
}

json permeability_json(const Permeability& k) {
  return {{"k", number(k.k)},
          {"flow_cluster_fraction", number(k.flow_cluster_fraction)},
          {"flowing_pore_fraction", number(k.flowing_pore_fraction)},
          {"pores", k.pores},
          {"throats", k.throats},
          {"flowing_clusters", k.flowing_clusters},
          {"unknowns", k.unknowns},
          {"iterations", k.iterations},
          {"residual", number(k.residual)},
          {"length", k.length},
          {"area", k.area},
          {"throat_model", std::string(name_in(throat_model_names, k.model))},
          {"throat_length", k.throat_length}};
}

json rattler_json(const RattlerCount& c) {
  return {{"particles", c.particles},
          {"fewer_than_4", c.fewer_than_4},
          {"none", c.none},
          {"fraction", number(c.fraction)}};
}

void add_structure(json& j, const AnalysisResult& a) {
  const auto& names = a.species_names;
  if (a.rdf) {
    json rdf = {{"bin_width", a.rdf->bin_width},
                {"r_max", a.rdf->r_max},
                {"references", a.rdf->references}};
    for (const RdfPair& p : a.rdf->pairs)
      rdf[pair_name(names, p.a, p.b)] = {{"r", a.rdf->r}, {"g", numbers(p.g)}};
    j["rdf"] = rdf;
  }
  if (a.order) {
    const BondOrder& o = *a.order;
    j["order"] = {{"Q4", number(o.Q4)},
                  {"Q6", number(o.Q6)},
                  {"bonds", o.bonds},
                  {"particles", o.particles},
                  {"q4", {{"mean", number(o.q4_mean)}, {"sd", number(o.q4_sd)}}},
                  {"q6", {{"mean", number(o.q6_mean)}, {"sd", number(o.q6_sd)}}},
                  {"crystal_fraction", number(o.crystal_fraction)}};
  }
  if (a.fabric) {
    const Fabric& f = *a.fabric;
    json tensor = json::array();
    for (const auto& row : f.tensor)
      tensor.push_back(numbers(std::vector<double>(row.begin(), row.end())));
    j["fabric"] = {
        {"contacts", f.contacts},
        {"tensor", tensor},
        {"eigenvalues", numbers(std::vector<double>(f.eigenvalues.begin(), f.eigenvalues.end()))},
        {"deviator_zz", number(f.deviator_zz)},
        {"anisotropy", number(f.anisotropy)}};
  }
  if (a.rattlers) {
    json r;
    for (std::size_t s = 0; s < a.rattlers->species.size() && s < names.size(); ++s)
      r[names[s]] = rattler_json(a.rattlers->species[s]);
    r["all"] = rattler_json(a.rattlers->all);
    j["rattlers"] = r;
  }
  if (a.coordination_vs_size) {
    j["coordination_vs_size"] = {{"radius", a.coordination_vs_size->radius},
                                 {"mean", a.coordination_vs_size->mean},
                                 {"n", a.coordination_vs_size->n}};
  }
  if (a.lacey) {
    const Lacey& l = *a.lacey;
    j["lacey"] = {{"index", number(l.index)},
                  {"cell_size", l.cell_size},
                  {"cells", l.cells},
                  {"small_fraction", number(l.small_fraction)},
                  {"beads_per_cell", number(l.beads_per_cell)}};
  }
}
}  // namespace

nlohmann::json analysis_report(const Packing& packing, const AnalysisSettings& settings,
                               std::uint64_t seed, bool keep_shallow_bed) {
  return analysis_report(analyze_packing(packing, settings, seed, keep_shallow_bed), seed);
}

nlohmann::json analysis_report(const AnalysisResult& a, std::uint64_t seed) {
  const auto& names = a.species_names;
  json report;
  report["particles"] = a.particles;
  report["species"] = names;
  report["seed"] = seed;
  report["contact_gap"] = a.contact_gap;
  report["capillary_radius"] = a.capillary_radius;
  report["contacts"] = {{"gap", a.contacts}, {"exact", a.exact_contacts}};
  report["packing_fraction"] = {{"global", number(a.fractions.global)},
                                {"sensor", number(a.fractions.sensor)},
                                {"fill_height", a.fractions.fill_height},
                                {"sensor_particles", a.fractions.sensor_particles},
                                {"sensor_region", region_json(a.fractions.sensor_region)}};
  const ObservableSet& wants = a.observables;
  if (wants(Observable::Coordination)) {
    report["coordination"] = coordination_json(a.coordination, names);
    report["coordination_exact"] = coordination_json(a.coordination_exact, names);
  }
  if (wants(Observable::Profile)) {
    json profile = {{"z", a.profile.z},
                    {"phi", a.profile.phi},
                    {"spacing", a.profile.spacing},
                    {"mean", number(a.profile.mean)},
                    {"sd_percent", number(a.profile.sd_percent)}};
    if (!a.radial.rho.empty()) {
      profile["radial"] = {{"rho", a.radial.rho}, {"phi", a.radial.phi}, {"width", a.radial.width}};
    }
    report["profile"] = profile;
  }
  if (wants(Observable::Network)) {
    json network;
    for (const auto& [name, stats] : a.networks) network[name] = network_json(stats);
    report["network"] = network;
  }
  if (wants(Observable::Parking)) {
    const Parking& p = a.parking;
    report["parking"] = {{"pair", pair_name(names, p.large, p.small)},
                         {"size_ratio", p.size_ratio},
                         {"parking_number", p.parking.mean},
                         {"parking_sd", p.parking.sd},
                         {"trials", p.parking.trials},
                         {"upper_bound", p.upper_bound},
                         {"max_count", p.max_count},
                         {"violations", p.violations},
                         {"checked", p.checked}};
  }
  if (wants(Observable::Windows)) {
    json windows;
    windows["all"] = window_json(a.windows.all);
    for (std::size_t s = 0; s < a.windows.species; ++s)
      for (std::size_t t = 0; t < a.windows.species; ++t)
        windows[pair_name(names, s, t)] = window_json(a.windows.of(s, t));
    json ratio;
    for (std::size_t s = 0; s < a.windows.pore_ratio.size(); ++s) {
      const PoreRatio& r = a.windows.pore_ratio[s];
      ratio[species_name(names, s)] = {
          {"mean", number(r.mean)}, {"sd", number(r.sd)}, {"count", r.count}};
    }
    windows["pore_ratio"] = ratio;
    report["windows"] = windows;
  }
  if (wants(Observable::Mixing)) {
    report["mixing"] = {{"pair", pair_name(names, a.mixing.large, a.mixing.small)},
                        {"mean", number(a.mixing.mean)},
                        {"sd", number(a.mixing.sd)},
                        {"sd_percent", number(a.mixing.sd_percent)}};
  }
  if (a.coordination_vs_gap)
    report["coordination_vs_gap"] = coordination_vs_gap_json(*a.coordination_vs_gap, names);
  // Per species φ (global, sensor, planar profile), the profile against z / fill height and
  // the sensor inset in both units (Hassan et al., §4 and Fig. 8; the 33 mm CT core).
  const PackingFractions& f = a.fractions;
  for (std::size_t s = 0; s < f.species_global.size(); ++s) {
    report["packing_fraction"]["species"][species_name(names, s)] = {
        {"global", number(f.species_global[s])}, {"sensor", number(f.species_sensor[s])}};
  }
  report["packing_fraction"]["sensor_inset"] = {{"wall_m", f.inset_metres.wall},
                                                {"base_m", f.inset_metres.base},
                                                {"top_m", f.inset_metres.top},
                                                {"wall_diameters", f.inset_diameters.wall},
                                                {"base_diameters", f.inset_diameters.base},
                                                {"top_diameters", f.inset_diameters.top}};
  if (wants(Observable::Profile)) {
    report["profile"]["fractional_height"] = a.profile.fractional_height;
    for (std::size_t s = 0; s < a.profile.species_phi.size(); ++s)
      report["profile"]["species"][species_name(names, s)]["phi"] = a.profile.species_phi[s];
  }
  if (a.tessellation) report["tessellation"] = tessellation_json(*a.tessellation, names);
  if (a.metal) report["metal"] = metal_json(*a.metal);
  if (a.permeability) report["permeability"] = permeability_json(*a.permeability);
  add_structure(report, a);
  if (!a.fractions.shallow_bed.empty()) {
    report["warnings"] = json::array(
        {a.fractions.shallow_bed +
         "; the packing is kept, its sensor figures are null and the observables measured in "
         "the sensor are left out"});
  }
  return report;
}

}  // namespace beadpack
