// Copyright (c) 2026 the beadpack authors
// SPDX-License-Identifier: MIT
// The analysis pipeline of Hassan et al. (see ../shared/seed), §2 and §4, for any packing.
#include "analysis/Analysis.hpp"

#include <algorithm>
#include <chrono>
#include <utility>

#include "analysis/Contacts.hpp"
#include "core/Errors.hpp"

namespace beadpack {

namespace {
// Adds the wall time of its scope to `out.step_seconds` under `name`.
class StepTimer {
 public:
  StepTimer(AnalysisResult& out, std::string name) : m_out(out), m_name(std::move(name)) {}
  StepTimer(const StepTimer&) = delete;
  StepTimer& operator=(const StepTimer&) = delete;
  ~StepTimer() {
    const std::chrono::duration<double> wall = std::chrono::steady_clock::now() - m_start;
    m_out.step_seconds.emplace_back(std::move(m_name), wall.count());
  }

 private:
  AnalysisResult& m_out;
  std::string m_name;
  std::chrono::steady_clock::time_point m_start = std::chrono::steady_clock::now();
};
}  // namespace

std::string species_name(const std::vector<std::string>& names, std::size_t s) {
  return s < names.size() ? names[s] : std::to_string(s + 1);
}

std::string pair_name(const std::vector<std::string>& names, std::size_t a, std::size_t b) {
  return species_name(names, a) + "-" + species_name(names, b);
}

double window_front_radius(const AnalysisSettings& settings) {
  return settings.gap ? 0.5 * *settings.gap : settings.capillary_radius();
}

AnalysisResult analyze_packing(const Packing& packing, const AnalysisSettings& settings,
                               std::uint64_t seed, bool keep_shallow_bed) {
  AnalysisResult out;
  out.particles = packing.size();
  out.species_names = packing.species_names;
  if (out.species_names.empty()) out.species_names.push_back("1");
  out.contact_gap = settings.contact_gap();
  if (!(out.contact_gap >= 0.0)) {
    throw InputError("analysis.gap = " + format_value(out.contact_gap) +
                     " m: the contact gap must be >= 0");
  }
  out.capillary_radius = window_front_radius(settings);
  if (packing.size() == 0) throw InputError("the packing has no particles to analyse");

  out.observables = ObservableSet::of(settings, packing.size());
  const ObservableSet& wants = out.observables;
  {
    const StepTimer timer(out, "packing_fraction");
    out.fractions = compute_packing_fractions(packing, settings.sensor_inset, keep_shallow_bed);
  }
  if (!out.fractions.shallow_bed.empty()) {
    // No sample to measure: what is measured in the sensor is left out, as when
    // [analysis] observables leaves it out; the profile (its sensor mean null), the parking
    // numbers and the tessellation do not need it.
    for (const auto& [o, name] : observable_names) {
      if (o != Observable::Profile && o != Observable::Parking && o != Observable::Tessellation)
        out.observables.turn_off(o);
    }
  }
  const Region& sensor = out.fractions.sensor_region;

  if (wants(Observable::Profile)) {
    const StepTimer timer(out, "profile");
    // Planes a quarter of the smallest diameter apart (at most 20000 of them).
    const double h = out.fractions.fill_height;
    const double spacing = std::max(0.5 * packing.min_radius(), h / 20000.0);
    out.profile = planar_profile(packing, container_region(packing.container, h), h, spacing,
                                 sensor.lower.z(), sensor.upper.z());
    if (packing.container.is_cylinder()) {
      const double d_max = 2.0 * packing.max_radius();
      out.radial = radial_profile(packing, packing.container.radius(), 0.25 * d_max,
                                  sensor.lower.z(), sensor.upper.z(), 0.25 * d_max);
    }
  }

  const Contacts contacts = [&] {
    const StepTimer timer(out, "contacts");
    return find_contacts(packing, out.contact_gap);
  }();
  out.contacts = contacts.size();
  out.exact_contacts =
      static_cast<std::size_t>(std::count(contacts.exact.begin(), contacts.exact.end(), 1));
  if (wants(Observable::Coordination) || wants(Observable::Mixing)) {
    const StepTimer timer(out, "coordination");
    out.coordination = compute_coordination(packing, contacts, sensor, false);
    out.coordination_exact = compute_coordination(packing, contacts, sensor, true);
  }
  if (wants(Observable::Network)) {
    const StepTimer timer(out, "network");
    out.networks.emplace_back("all", compute_network(packing, contacts, std::nullopt, sensor));
    for (std::size_t s = 0; s < out.species_names.size(); ++s) {
      out.networks.emplace_back(pair_name(out.species_names, s, s),
                                compute_network(packing, contacts, s, sensor));
    }
  }
  if (wants(Observable::Windows)) {
    const StepTimer timer(out, "windows");
    out.windows = compute_windows(packing, contacts, sensor, out.capillary_radius);
  }
  if (wants(Observable::Parking)) {
    const StepTimer timer(out, "parking");
    out.parking = compute_parking(packing, contacts, settings.parking_trials, seed);
  }
  if (wants(Observable::Mixing)) out.mixing = compute_mixing(packing, out.coordination);
  if (wants(Observable::CoordinationVsGap)) {
    const StepTimer timer(out, "coordination_vs_gap");
    const std::vector<double> gaps =
        settings.gaps.empty() ? default_gaps(out.capillary_radius) : settings.gaps;
    // One neighbor pass serves every gap: the contacts at the report's gap when it is the
    // widest, else one wider pass.
    if (gaps.back() <= contacts.gap) {
      out.coordination_vs_gap = compute_coordination_vs_gap(packing, contacts, sensor, gaps);
    } else {
      out.coordination_vs_gap =
          compute_coordination_vs_gap(packing, find_contacts(packing, gaps.back()), sensor, gaps);
    }
  }
  if (wants(Observable::Tessellation)) {
    const StepTimer timer(out, "tessellation");
    out.tessellation = compute_tessellation(packing, out.fractions.fill_height);
  }
  // Pore network of the replicated metal: the rings the front leaves and the flow through the
  // windows, both in the sensor region (the sample); same r_c as the windows.
  if (wants(Observable::Metal)) {
    const StepTimer timer(out, "metal");
    out.metal = compute_metal_density(packing, contacts, sensor, out.fractions.sensor,
                                      out.capillary_radius);
  }
  if (wants(Observable::Permeability)) {
    const StepTimer timer(out, "permeability");
    out.permeability = compute_permeability(packing, contacts, sensor, out.capillary_radius,
                                            settings.throat_model);
  }
  // Structure: g_ab(r), bond order, fabric, rattlers, CN by size, Lacey index.
  if (wants(Observable::Rdf)) {
    const StepTimer timer(out, "rdf");
    out.rdf = compute_radial_distribution(
        packing, sensor, container_region(packing.container, out.fractions.fill_height),
        default_rdf_settings(packing));
  }
  if (wants(Observable::Order)) {
    const StepTimer timer(out, "order");
    out.order = compute_bond_order(packing, contacts, sensor);
  }
  if (wants(Observable::Fabric)) {
    const StepTimer timer(out, "fabric");
    out.fabric = compute_fabric(packing, contacts, sensor);
  }
  if (wants(Observable::Rattlers)) {
    const StepTimer timer(out, "rattlers");
    out.rattlers = compute_rattlers(packing, contacts, sensor);
  }
  if (wants(Observable::CoordinationVsSize)) {
    const StepTimer timer(out, "coordination_vs_size");
    out.coordination_vs_size = compute_coordination_by_size(packing, contacts, sensor);
  }
  if (wants(Observable::Lacey)) {
    const StepTimer timer(out, "lacey");
    out.lacey = compute_lacey(packing, sensor, small_species(packing),
                              settings.lacey_cell * 2.0 * packing.max_radius());
  }
  return out;
}

}  // namespace beadpack
