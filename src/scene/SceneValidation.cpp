// Copyright (c) 2026 the beadpack authors
// SPDX-License-Identifier: MIT
//
// validate(Scene): the one place where scene values are checked. The reader checks only
// that a key has the right type; what values it may take is decided here, for a scene read
// from a file and for one built in code alike.
#include <algorithm>
#include <cmath>
#include <numeric>
#include <string>

#include "scene/Population.hpp"
#include "scene/Scene.hpp"
#include "scene/SceneFields.hpp"

namespace beadpack {

namespace {

std::string joined(std::string_view prefix, std::string_view key) {
  return std::string(prefix) + "." + std::string(key);
}

void check(double value, const std::string& key, const Range& rule) {
  if (!std::isfinite(value))
    throw SceneError(key, "= " + format_value(value) + " is not finite; allowed: " + rule.text());
  if (!rule.contains(value))
    throw SceneError(key, "= " + format_value(value) + " is out of range; allowed: " + rule.text());
}

void check(std::int64_t value, const std::string& key, const IntRange& rule) {
  if (!rule.contains(value))
    throw SceneError(key,
                     "= " + std::to_string(value) + " is out of range; allowed: " + rule.text());
}

template <class S, std::size_t N>
void check_all(const S& section, std::string_view prefix,
               const std::array<fields::Number<S>, N>& table) {
  for (const auto& f : table) check(section.*f.member, joined(prefix, f.key), f.rule);
}

template <class S, std::size_t N>
void check_all(const S& section, std::string_view prefix,
               const std::array<fields::Integer<S>, N>& table) {
  for (const auto& f : table) check(std::int64_t{section.*f.member}, joined(prefix, f.key), f.rule);
}

void check_container(const Container& c) {
  if (c.is_cylinder()) {
    check(c.diameter, "container.diameter", rules::vessel_length);
    check(c.height, "container.height", rules::vessel_length);
    return;
  }
  for (int a = 0; a < 3; ++a) check(c.size[a], "container.size", rules::vessel_length);
}

void check_distribution(const SizeDistribution& d, const std::string& key) {
  using Kind = SizeDistribution::Kind;
  if (d.kind == Kind::Fixed) {
    check(d.value, key + ".value", rules::bead_diameter);
    return;
  }
  if (d.kind == Kind::Normal) {
    check(d.mean, key + ".mean", rules::bead_diameter);
    // No spread at all is one size: say which table gives it.
    if (d.sd == 0.0)
      throw SceneError(key + ".sd",
                       "= 0: a normal distribution needs sd > 0; for beads of one "
                       "size write { distribution = \"fixed\", value = " +
                           format_value(d.mean) + " }");
    check(d.sd, key + ".sd", rules::positive);
  }
  check(d.min, key + ".min", rules::bead_diameter);
  check(d.max, key + ".max", rules::bead_diameter);
  if (!(d.min < d.max)) {
    throw SceneError(key + ".min", "= " + format_value(d.min) +
                                       " must be less than max = " + format_value(d.max));
  }
  if (d.kind == Kind::Normal && (d.mean < d.min || d.mean > d.max)) {
    throw SceneError(key + ".mean", "= " + format_value(d.mean) + " must lie in [min, max] = [" +
                                        format_value(d.min) + ", " + format_value(d.max) + "]");
  }
}

// Control characters (C0 and DEL): a name is written into terminals, CSV, JSON and folders.
bool has_control(std::string_view text) {
  return std::any_of(text.begin(), text.end(), [](char c) {
    const auto u = static_cast<unsigned char>(c);
    return u < 0x20 || u == 0x7f;
  });
}

std::string quoted(std::string_view text) {
  std::string out = "\"";
  for (const char c : text) {
    const auto u = static_cast<unsigned char>(c);
    if (u < 0x20 || u == 0x7f) {
      static constexpr char hex[] = "0123456789abcdef";
      out += "\\x";
      out += hex[u >> 4];
      out += hex[u & 15];
    } else {
      out += c;
    }
  }
  return out + "\"";
}

// The scene name is a file-name component (runs/<name>-<method>-<seed>): nothing in it may
// leave the output folder or be read as a flag.
void check_name(const std::string& name) {
  const auto refuse = [&](const std::string& why) {
    throw SceneError("name", "= " + quoted(name) + " " + why + "; allowed: " + rules::name_text);
  };
  if (name.empty()) refuse("is empty");
  if (name.size() > rules::max_name_length)
    refuse("is " + std::to_string(name.size()) + " characters long");
  if (name == "." || name == "..") refuse("names a folder, not a file");
  if (name.find_first_of("/\\") != std::string::npos) refuse("holds a path separator");
  if (has_control(name)) refuse("holds a control character");
  if (name.front() == '-') refuse("starts with '-' (it would read as a flag)");
}

void check_species_name(const std::string& name, const std::string& key) {
  const auto refuse = [&](const std::string& why) {
    throw SceneError(key,
                     "= " + quoted(name) + " " + why + "; allowed: " + rules::species_name_text);
  };
  if (name.empty()) refuse("is empty");
  if (name.size() > rules::max_species_name_length)
    refuse("is " + std::to_string(name.size()) + " characters long");
  if (has_control(name)) refuse("holds a control character");
  if (const auto at = name.find_first_of(",\".=/\\"); at != std::string::npos)
    refuse("holds '" + std::string(1, name[at]) + "'");
  if (name.front() == ' ' || name.back() == ' ') refuse("starts or ends with a blank");
}

}  // namespace

void fields::check_species(const std::vector<Species>& species) {
  if (species.empty())
    throw SceneError("species", "is missing or empty: give at least one [[species]] table");
  for (std::size_t k = 0; k < species.size(); ++k) {
    const std::string key = "species[" + std::to_string(k) + "]";
    const Species& s = species[k];
    if (s.name.empty())
      throw SceneError(key + ".name", "is missing or empty (a species needs a name, e.g. \"L\")");
    check_species_name(s.name, key + ".name");
    for (std::size_t j = 0; j < k; ++j) {
      if (species[j].name == s.name)
        throw SceneError(key + ".name", "= \"" + s.name + "\" is defined twice");
    }
    check(s.density, key + ".density", rules::density);
    check_distribution(s.diameter, key + ".diameter");
  }
}

namespace {

void check_composition(const Composition& c, const std::vector<Species>& species,
                       const Container& container) {
  if (c.volume_fractions.size() != species.size()) {
    throw SceneError("composition.volume_fractions",
                     "holds " + std::to_string(c.volume_fractions.size()) + " fractions for " +
                         std::to_string(species.size()) + " species");
  }
  for (std::size_t k = 0; k < species.size(); ++k) {
    check(c.volume_fractions[k], "composition.volume_fractions." + species[k].name,
          rules::unit_interval);
  }
  const double sum = std::accumulate(c.volume_fractions.begin(), c.volume_fractions.end(), 0.0);
  // Fractions written to a few digits (0.333, 0.667) are accepted; anything further off is
  // a mistake, not round-off.
  if (std::abs(sum - 1.0) > 1e-6) {
    throw SceneError("composition.volume_fractions",
                     "sum to " + format_value(sum) + "; they must sum to 1");
  }
  if (c.count.has_value() == c.fill_height.has_value()) {
    throw SceneError("composition.count",
                     "give exactly one of count (number of beads) and fill_height (m)");
  }
  if (c.count) {
    // A count beyond int64 is out of range anyway; clamp so the message shows a number.
    const auto n = static_cast<std::int64_t>(std::min<std::size_t>(*c.count, INT64_MAX));
    check(n, "composition.count", rules::count);
  }
  if (c.fill_height) {
    check(*c.fill_height, "composition.fill_height", rules::positive);
    if (*c.fill_height > container.top()) {
      throw SceneError("composition.fill_height", "= " + format_value(*c.fill_height) +
                                                      " m is above the container top (" +
                                                      format_value(container.top()) + " m)");
    }
  }
}

// With rolling_model = "length", μ_r is the lever arm of the torque: beyond a bead's radius
// it would lie outside the bead, so a larger value is a unit slip (a cdt coefficient).
void check_rolling_arm(double mu_r, const std::string& key, double radius,
                       const std::string& beads) {
  if (mu_r > radius)
    throw SceneError(key, "= " + format_value(mu_r) +
                              " m is larger than the smallest bead radius " + beads + " (" +
                              format_value(radius) +
                              " m): with rolling_model = \"length\" it is a length in metres; "
                              "allowed: [0, " +
                              format_value(radius) + "]");
}

void check_material(const Material& m, const Scene& s) {
  check_all(m, "material", fields::material);
  if (m.cohesion != 0.0) {
    throw SceneError("material.cohesion", "= " + format_value(m.cohesion) +
                                              ": cohesion is not modelled (beadpack models dry, "
                                              "cohesionless beads, as the paper does); allowed: 0");
  }
  const bool length = m.rolling_model == Material::RollingModel::Length;
  if (length)
    check_rolling_arm(m.rolling_friction, "material.rolling_friction", 0.5 * s.smallest_diameter(),
                      "of any species");
  std::string names;
  for (const auto& sp : s.species) names += (names.empty() ? "" : ", ") + sp.name;
  for (std::size_t k = 0; k < m.pairs.size(); ++k) {
    const Material::PairOverride& o = m.pairs[k];
    const std::string key = "material.pairs." + o.first + "-" + o.second;
    const auto a = s.species_index(o.first);
    const auto b = s.species_index(o.second);
    if (!a || !b) throw SceneError(key, "names a species that is not defined; defined: " + names);
    for (std::size_t j = 0; j < k; ++j) {
      const Material::PairOverride& p = m.pairs[j];
      if ((p.first == o.first && p.second == o.second) ||
          (p.first == o.second && p.second == o.first))
        throw SceneError(key, "gives the pair " + p.first + "-" + p.second +
                                  " a second time (a pair is unordered)");
    }
    if (o.friction) check(*o.friction, key + ".friction", fields::pair_coefficient);
    if (o.rolling_friction) {
      check(*o.rolling_friction, key + ".rolling_friction", fields::pair_coefficient);
      if (length)
        check_rolling_arm(
            *o.rolling_friction, key + ".rolling_friction",
            0.5 * std::min(s.species[*a].diameter.smallest(), s.species[*b].diameter.smallest()),
            "of species " + o.first + " and " + o.second);
    }
    if (o.restitution) check(*o.restitution, key + ".restitution", rules::restitution);
  }
}

// Every bead must fit the vessel across and below its top.
void check_fit(const Scene& s) {
  const double largest = s.largest_diameter();
  const double room =
      s.container.is_cylinder() ? s.container.diameter : s.container.size.minCoeff();
  for (std::size_t k = 0; k < s.species.size(); ++k) {
    if (s.species[k].diameter.largest() >= room) {
      throw SceneError("species[" + std::to_string(k) + "].diameter",
                       "a bead of " + format_value(s.species[k].diameter.largest()) +
                           " m does not fit the container (" + format_value(room) + " m across)");
    }
  }
  if (s.container.top() <= largest) {
    throw SceneError("container", "is " + format_value(s.container.top()) +
                                      " m high, not more than the largest bead (" +
                                      format_value(largest) + " m)");
  }
}

// coordination_vs_gap's gaps: each a gap, ascending, so the curve reads left to right and a
// repeated gap (a typo) is not silently counted twice.
void check_gaps(const std::vector<double>& gaps) {
  if (gaps.size() > fields::max_gaps)
    throw SceneError("analysis.gaps", "has " + std::to_string(gaps.size()) +
                                          " entries; allowed: at most " +
                                          std::to_string(fields::max_gaps));
  for (std::size_t k = 0; k < gaps.size(); ++k) {
    const std::string key = "analysis.gaps[" + std::to_string(k) + "]";
    check(gaps[k], key, fields::gap);
    if (k > 0 && !(gaps[k] > gaps[k - 1]))
      throw SceneError(key, "= " + format_value(gaps[k]) + " m is not above the gap before it (" +
                                format_value(gaps[k - 1]) + " m): gaps must ascend");
  }
}

// A surface gap wider than the largest bead bridges beads that do not touch: no contact
// rule means that, and the contact search would visit every bead within it.
void check_gap_lengths(const AnalysisSettings& a, double largest) {
  const std::string limit =
      "; allowed: at most the largest bead diameter (" + format_value(largest) + " m)";
  if (a.contact_gap() > largest) {
    if (a.gap)
      throw SceneError("analysis.gap", "= " + format_value(*a.gap) + " m is too wide" + limit);
    throw SceneError("analysis.capillary.pressure",
                     "= " + format_value(a.capillary.pressure) +
                         " Pa gives a contact gap 2 r_c = " + format_value(a.contact_gap()) + " m" +
                         limit + " (raise the pressure or give analysis.gap)");
  }
  for (std::size_t k = 0; k < a.gaps.size(); ++k) {
    if (a.gaps[k] > largest)
      throw SceneError("analysis.gaps[" + std::to_string(k) + "]",
                       "= " + format_value(a.gaps[k]) + " m is too wide" + limit);
  }
}

// Every species the fractions ask for gets a bead: a species whose share rounds to no bead
// would vanish from the packing without a word.
void check_species_counts(const Scene& s) {
  const std::size_t count = planned_count(s);
  const std::vector<std::size_t> n = species_counts(s, count);
  for (std::size_t k = 0; k < s.species.size(); ++k) {
    if (s.composition.volume_fractions[k] > 0.0 && n[k] == 0) {
      std::string counts;
      for (std::size_t j = 0; j < s.species.size(); ++j)
        counts += (j ? ", " : "") + s.species[j].name + " " + std::to_string(n[j]);
      throw SceneError(s.composition.count ? "composition.count" : "composition.fill_height",
                       "gives species \"" + s.species[k].name + "\" (volume fraction " +
                           format_value(s.composition.volume_fractions[k]) +
                           ") no bead: " + std::to_string(count) + " beads split as " + counts +
                           "; raise the count, or give \"" + s.species[k].name +
                           "\" a fraction of 0");
    }
  }
}

}  // namespace

void validate(const Scene& s) {
  check_name(s.name);
  check_container(s.container);
  fields::check_species(s.species);
  check_composition(s.composition, s.species, s.container);
  if (s.material) check_material(*s.material, s);
  check_all(s.dem, "dem", fields::dem);
  check_all(s.deposition, "deposition", fields::deposition);
  check_all(s.ls, "ls", fields::ls);
  check_all(s.analysis.capillary, "analysis.capillary", fields::capillary);
  if (s.analysis.gap) check(*s.analysis.gap, "analysis.gap", fields::gap);
  check_gaps(s.analysis.gaps);
  check_all(s.analysis.sensor_inset, "analysis.sensor_inset", fields::sensor_inset);
  check_all(s.analysis, "analysis", fields::analysis);
  check_all(s.analysis, "analysis", fields::analysis_numbers);
  check_fit(s);
  check_gap_lengths(s.analysis, s.largest_diameter());
  check_species_counts(s);
}

}  // namespace beadpack
