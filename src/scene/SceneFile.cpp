// Copyright (c) 2026 the beadpack authors
// SPDX-License-Identifier: MIT
//
// The only TOML code of beadpack: scene text → validated Scene, and Scene → text. Every
// message names the origin (file), the key (dotted, with the line when toml++ knows it), the
// value and what is allowed.
#include "scene/SceneFile.hpp"

#include <toml++/toml.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <numeric>
#include <set>
#include <sstream>

#include "core/Errors.hpp"

namespace beadpack {

namespace {

// ---------------------------------------------------------------------------------------
// Messages

std::size_t edit_distance(std::string_view a, std::string_view b) {
  std::vector<std::size_t> row(b.size() + 1);
  std::iota(row.begin(), row.end(), 0);
  for (std::size_t i = 1; i <= a.size(); ++i) {
    std::size_t diagonal = row[0];
    row[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const std::size_t up = row[j];
      row[j] = std::min({row[j] + 1, row[j - 1] + 1, diagonal + (a[i - 1] == b[j - 1] ? 0 : 1)});
      diagonal = up;
    }
  }
  return row[b.size()];
}

std::string nearest(std::string_view key, const std::vector<std::string>& allowed) {
  std::string best;
  std::size_t best_distance = std::string::npos;
  for (const auto& candidate : allowed) {
    const std::size_t d = edit_distance(key, candidate);
    if (d < best_distance) {
      best_distance = d;
      best = candidate;
    }
  }
  // Only suggest what is plausibly a typo.
  return best_distance <= std::max<std::size_t>(2, key.size() / 3) ? best : std::string();
}

std::string join(const std::vector<std::string>& items) {
  std::string out;
  for (std::size_t i = 0; i < items.size(); ++i) out += (i ? ", " : "") + items[i];
  return out;
}

std::string describe(const toml::node& node) {
  if (auto v = node.as_floating_point()) return format_value(v->get());
  if (auto v = node.as_integer()) return std::to_string(v->get());
  if (auto v = node.as_boolean()) return v->get() ? "true" : "false";
  if (auto v = node.as_string()) return "\"" + v->get() + "\"";
  if (node.is_table()) return "a table";
  if (node.is_array()) return "an array";
  return "a value";
}

std::string type_name(const toml::node& node) {
  switch (node.type()) {
    case toml::node_type::string:
      return "a string";
    case toml::node_type::integer:
      return "an integer";
    case toml::node_type::floating_point:
      return "a number";
    case toml::node_type::boolean:
      return "a boolean";
    case toml::node_type::table:
      return "a table";
    case toml::node_type::array:
      return "an array";
    default:
      return "a date/time";
  }
}

// ---------------------------------------------------------------------------------------
// A reader over one table that records which keys were used, so that every unknown key
// is reported (with the nearest valid one).

class TableReader {
 public:
  TableReader(const toml::table& table, std::string path, const std::string& origin)
      : m_table(table), m_path(std::move(path)), m_origin(origin) {}

  [[noreturn]] void fail(const std::string& key, const toml::node* node,
                         const std::string& what) const {
    std::string where = m_origin + ": " + qualified(key);
    if (node && node->source().begin.line > 0) {
      where += " (line " + std::to_string(node->source().begin.line) + ")";
    }
    throw InputError(where + ": " + what);
  }

  std::string qualified(const std::string& key) const {
    return m_path.empty() ? key : m_path + "." + key;
  }

  const toml::node* find(const std::string& key) {
    m_known.push_back(key);
    return m_table.get(key);
  }

  bool has(const std::string& key) const { return m_table.get(key) != nullptr; }

  double number(const std::string& key, double fallback, const char* rule) {
    const toml::node* node = find(key);
    if (!node) return fallback;
    return number_node(key, *node, rule);
  }

  std::optional<double> optional_number(const std::string& key, const char* rule) {
    const toml::node* node = find(key);
    if (!node) return std::nullopt;
    return number_node(key, *node, rule);
  }

  /// For a missing key: the table's key that looks like a typo of it, if any.
  std::string typo_hint(const std::string& key) const {
    std::vector<std::string> present;
    for (const auto& [k, v] : m_table) present.emplace_back(k.str());
    const std::string near = nearest(key, present);
    return near.empty() || near == key ? ""
                                       : "; found unknown key " + qualified(near) + " (a typo?)";
  }

  double required_number(const std::string& key, const char* rule) {
    const toml::node* node = find(key);
    if (!node)
      fail(key, nullptr, "is missing (a number " + std::string(rule) + ")" + typo_hint(key));
    return number_node(key, *node, rule);
  }

  double number_node(const std::string& key, const toml::node& node, const char* rule) const {
    double value = 0.0;
    if (auto f = node.as_floating_point()) {
      value = f->get();
    } else if (auto i = node.as_integer()) {
      value = static_cast<double>(i->get());
    } else {
      fail(key, &node,
           "is " + type_name(node) + " (" + describe(node) + "); expected a number " + rule);
    }
    if (!std::isfinite(value))
      fail(key, &node, "= " + describe(node) + " is not finite; allowed: " + rule);
    if (!check_rule(value, rule))
      fail(key, &node, "= " + describe(node) + " is out of range; allowed: " + rule);
    return value;
  }

  std::int64_t integer(const std::string& key, std::int64_t fallback, std::int64_t min,
                       std::int64_t max) {
    const toml::node* node = find(key);
    if (!node) return fallback;
    return integer_node(key, *node, min, max);
  }

  std::int64_t integer_node(const std::string& key, const toml::node& node, std::int64_t min,
                            std::int64_t max) const {
    const std::string allowed =
        "an integer in [" + std::to_string(min) + ", " + std::to_string(max) + "]";
    std::int64_t value = 0;
    if (auto i = node.as_integer()) {
      value = i->get();
    } else if (auto f = node.as_floating_point(); f && std::isfinite(f->get()) &&
                                                  f->get() == std::floor(f->get()) &&
                                                  std::abs(f->get()) < 9e15) {
      value = static_cast<std::int64_t>(f->get());  // 5e3 is a fine way to write a count
    } else {
      fail(key, &node, "= " + describe(node) + " is " + type_name(node) + "; expected " + allowed);
    }
    if (value < min || value > max)
      fail(key, &node, "= " + describe(node) + " is out of range; allowed: " + allowed);
    return value;
  }

  bool boolean(const std::string& key, bool fallback) {
    const toml::node* node = find(key);
    if (!node) return fallback;
    if (auto b = node->as_boolean()) return b->get();
    fail(key, node,
         "is " + type_name(*node) + " (" + describe(*node) + "); expected true or false");
  }

  std::string choice(const std::string& key, const std::string& fallback,
                     const std::vector<std::string>& allowed) {
    const toml::node* node = find(key);
    if (!node) {
      if (fallback.empty())
        fail(key, nullptr, "is missing; allowed: " + join(allowed) + typo_hint(key));
      return fallback;
    }
    auto s = node->as_string();
    if (!s)
      fail(key, node,
           "is " + type_name(*node) + " (" + describe(*node) + "); expected one of " +
               join(allowed));
    const std::string value = s->get();
    if (std::find(allowed.begin(), allowed.end(), value) == allowed.end()) {
      const std::string hint = nearest(value, allowed);
      fail(key, node,
           "= \"" + value + "\" is not allowed; allowed: " + join(allowed) +
               (hint.empty() ? "" : " (did you mean \"" + hint + "\"?)"));
    }
    return value;
  }

  std::string string(const std::string& key, const std::string& fallback) {
    const toml::node* node = find(key);
    if (!node) return fallback;
    auto s = node->as_string();
    if (!s)
      fail(key, node, "is " + type_name(*node) + " (" + describe(*node) + "); expected a string");
    return s->get();
  }

  const toml::table* table(const std::string& key) {
    const toml::node* node = find(key);
    if (!node) return nullptr;
    if (auto t = node->as_table()) return t;
    fail(key, node, "is " + type_name(*node) + " (" + describe(*node) + "); expected a table");
  }

  /// Every key not asked for is an error, with the nearest valid key as a hint.
  void finish() const {
    for (const auto& [key, node] : m_table) {
      const std::string k(key.str());
      if (std::find(m_known.begin(), m_known.end(), k) != m_known.end()) continue;
      const std::string hint = nearest(k, m_known);
      fail(k, &node,
           "unknown key" +
               (hint.empty() ? std::string() : " (did you mean \"" + qualified(hint) + "\"?)") +
               "; allowed here: " + join(m_known));
    }
  }

  const std::string& path() const { return m_path; }
  const std::string& origin() const { return m_origin; }

 private:
  // Rules are written the way messages show them: "> 0", ">= 0", "in (0, 1]", ...
  static bool check_rule(double v, std::string_view rule) {
    if (rule == "> 0") return v > 0.0;
    if (rule == ">= 0") return v >= 0.0;
    if (rule == "in (0, 1]") return v > 0.0 && v <= 1.0;
    if (rule == "in [0, 1]") return v >= 0.0 && v <= 1.0;
    if (rule == "in (-1, 0.5)") return v > -1.0 && v < 0.5;
    if (rule == "in [0, 180]") return v >= 0.0 && v <= 180.0;
    if (rule == "> 1") return v > 1.0;  // a reduced pressure: 1 is the ideal gas
    // A random start must be reachable by sequential placement (RSA jams near 0.38).
    if (rule == "in (0, 0.45]") return v > 0.0 && v <= 0.45;
    return true;
  }

  const toml::table& m_table;
  std::string m_path;
  const std::string& m_origin;
  std::vector<std::string> m_known;
};

// ---------------------------------------------------------------------------------------
// Sections

SizeDistribution read_distribution(TableReader& parent, const std::string& key) {
  const toml::table* table = parent.table(key);
  if (!table)
    parent.fail(key, nullptr,
                "is missing (a table like { distribution = \"fixed\", value = 2e-3 })");
  TableReader t(*table, parent.qualified(key), parent.origin());
  const std::string kind = t.choice("distribution", "", {"fixed", "uniform", "normal"});
  SizeDistribution d;
  if (kind == "fixed") {
    d = SizeDistribution::fixed(t.required_number("value", "> 0"));
  } else if (kind == "uniform") {
    d = SizeDistribution::uniform(t.required_number("min", "> 0"), t.required_number("max", "> 0"));
  } else {
    d = SizeDistribution::normal(t.required_number("mean", "> 0"), t.required_number("sd", "> 0"),
                                 t.required_number("min", "> 0"), t.required_number("max", "> 0"));
  }
  t.finish();
  if (kind != "fixed" && !(d.min < d.max)) {
    t.fail("min", table->get("min"),
           "= " + format_value(d.min) + " must be less than max = " + format_value(d.max));
  }
  if (kind == "normal" && (d.mean < d.min || d.mean > d.max)) {
    t.fail("mean", table->get("mean"),
           "= " + format_value(d.mean) + " must lie in [min, max] = [" + format_value(d.min) +
               ", " + format_value(d.max) + "]");
  }
  return d;
}

Container read_container(TableReader& root) {
  const toml::table* table = root.table("container");
  if (!table) root.fail("container", nullptr, "is missing (a [container] table)");
  TableReader t(*table, "container", root.origin());
  const std::string shape = t.choice("shape", "", {"cylinder", "box"});
  Container c;
  if (shape == "cylinder") {
    c = Container::cylinder(t.required_number("diameter", "> 0"),
                            t.required_number("height", "> 0"));
  } else {
    const toml::node* size = t.find("size");
    const auto* array = size ? size->as_array() : nullptr;
    if (!array || array->size() != 3)
      t.fail("size", size, "must be an array of three lengths [lx, ly, lz] > 0");
    Vec3 s;
    for (std::size_t a = 0; a < 3; ++a)
      s[static_cast<int>(a)] = t.number_node("size", *array->get(a), "> 0");
    std::array<bool, 3> periodic{false, false, false};
    if (const toml::node* p = t.find("periodic")) {
      const auto* flags = p->as_array();
      if (!flags || flags->size() != 3)
        t.fail("periodic", p, "must be an array of three booleans [px, py, pz]");
      for (std::size_t a = 0; a < 3; ++a) {
        auto b = flags->get(a)->as_boolean();
        if (!b) t.fail("periodic", p, "must be an array of three booleans [px, py, pz]");
        periodic[a] = b->get();
      }
    }
    c = Container::box(s, periodic);
  }
  t.finish();
  return c;
}

std::vector<Species> read_species(TableReader& root) {
  const toml::node* node = root.find("species");
  const toml::array* array = node ? node->as_array() : nullptr;
  if (!array || array->empty()) {
    root.fail("species", node, "is missing or empty: give at least one [[species]] table");
  }
  std::vector<Species> species;
  for (std::size_t k = 0; k < array->size(); ++k) {
    const toml::table* table = array->get(k)->as_table();
    const std::string path = "species[" + std::to_string(k) + "]";
    if (!table) root.fail(path, array->get(k), "must be a table ([[species]])");
    TableReader t(*table, path, root.origin());
    Species s;
    s.name = t.string("name", "");
    if (s.name.empty())
      t.fail("name", table->get("name"),
             "is missing or empty (a species needs a name, e.g. \"L\")");
    for (const auto& other : species) {
      if (other.name == s.name)
        t.fail("name", table->get("name"), "= \"" + s.name + "\" is defined twice");
    }
    s.density = t.required_number("density", "> 0");
    s.diameter = read_distribution(t, "diameter");
    t.finish();
    species.push_back(std::move(s));
  }
  return species;
}

Composition read_composition(TableReader& root, const std::vector<Species>& species,
                             const Container& container) {
  const toml::table* table = root.table("composition");
  if (!table) root.fail("composition", nullptr, "is missing (a [composition] table)");
  TableReader t(*table, "composition", root.origin());
  Composition c;
  c.volume_fractions.assign(species.size(), 0.0);
  const toml::node* vf_node = t.find("volume_fractions");
  const toml::table* vf = vf_node ? vf_node->as_table() : nullptr;
  if (!vf) {
    t.fail("volume_fractions", vf_node,
           "is missing or not a table; give e.g. { L = 0.75, S = 0.25 }");
  }
  std::vector<std::string> names;
  for (const auto& s : species) names.push_back(s.name);
  TableReader fractions(*vf, "composition.volume_fractions", root.origin());
  for (const auto& [key, value] : *vf) {
    const std::string name(key.str());
    const auto it = std::find(names.begin(), names.end(), name);
    if (it == names.end()) {
      const std::string hint = nearest(name, names);
      fractions.fail(name, &value,
                     "names no defined species; defined: " + join(names) +
                         (hint.empty() ? "" : " (did you mean \"" + hint + "\"?)"));
    }
    c.volume_fractions[static_cast<std::size_t>(it - names.begin())] =
        fractions.number_node(name, value, "in [0, 1]");
  }
  const double sum = std::accumulate(c.volume_fractions.begin(), c.volume_fractions.end(), 0.0);
  // Fractions written to a few digits (0.333, 0.667) are accepted; anything further off is
  // a mistake, not round-off.
  if (std::abs(sum - 1.0) > 1e-6) {
    t.fail("volume_fractions", vf_node, "sum to " + format_value(sum) + "; they must sum to 1");
  }
  const bool has_count = t.has("count");
  const bool has_fill = t.has("fill_height");
  if (has_count == has_fill) {
    t.fail("count", table->get("count"),
           "give exactly one of count (number of beads) and fill_height (m)");
  }
  if (has_count) c.count = static_cast<std::size_t>(t.integer("count", 0, 1, 100'000'000));
  if (has_fill) {
    c.fill_height = t.required_number("fill_height", "> 0");
    if (*c.fill_height > container.top()) {
      t.fail("fill_height", table->get("fill_height"),
             "= " + format_value(*c.fill_height) + " m is above the container top (" +
                 format_value(container.top()) + " m)");
    }
  }
  t.finish();
  return c;
}

Material read_material(const toml::table& table, const std::string& origin) {
  TableReader t(table, "material", origin);
  Material m;
  m.normal_model = t.choice("normal_model", "hertz", {"hertz", "linear"}) == "hertz"
                       ? Material::NormalModel::Hertz
                       : Material::NormalModel::Linear;
  m.youngs_modulus = t.number("youngs_modulus", m.youngs_modulus, "> 0");
  m.poisson_ratio = t.number("poisson_ratio", m.poisson_ratio, "in (-1, 0.5)");
  m.stiffness = t.number("stiffness", m.stiffness, "> 0");
  m.restitution = t.number("restitution", m.restitution, "in (0, 1]");
  m.friction = t.number("friction", m.friction, ">= 0");
  m.wall_friction = t.number("wall_friction", m.wall_friction, ">= 0");
  m.rolling_friction = t.number("rolling_friction", m.rolling_friction, ">= 0");
  m.cohesion = t.number("cohesion", 0.0, ">= 0");
  if (m.cohesion != 0.0) {
    t.fail("cohesion", table.get("cohesion"),
           "= " + format_value(m.cohesion) +
               ": cohesion is not modelled (beadpack models dry, "
               "cohesionless beads, as the paper does); allowed: 0");
  }
  t.finish();
  return m;
}

DemSettings read_dem(const toml::table& table, const std::string& origin) {
  TableReader t(table, "dem", origin);
  DemSettings d;
  d.dt_factor = t.number("dt_factor", d.dt_factor, "> 0");
  d.settle_speed = t.number("settle_speed", d.settle_speed, "> 0");
  d.max_time = t.number("max_time", d.max_time, "> 0");
  d.allow_unstable = t.boolean("allow_unstable", d.allow_unstable);
  d.insert_speed = t.number("insert_speed", d.insert_speed, ">= 0");
  d.insert_speed_spread = t.number("insert_speed_spread", d.insert_speed_spread, ">= 0");
  d.skin = t.number("skin", d.skin, "> 0");
  d.settle_window = t.number("settle_window", d.settle_window, "> 0");
  d.gravity = t.number("gravity", d.gravity, "> 0");
  t.finish();
  return d;
}

DepositionSettings read_deposition(const toml::table& table, const std::string& origin) {
  TableReader t(table, "deposition", origin);
  DepositionSettings d;
  d.trials = static_cast<int>(t.integer("trials", d.trials, 1, 1000));
  d.max_rolls = static_cast<int>(t.integer("max_rolls", d.max_rolls, 1, 1'000'000));
  t.finish();
  return d;
}

LsSettings read_ls(const toml::table& table, const std::string& origin) {
  TableReader t(table, "ls", origin);
  LsSettings l;
  l.boundary = t.choice("boundary", "container", {"container", "periodic"}) == "container"
                   ? LsSettings::Boundary::Container
                   : LsSettings::Boundary::Periodic;
  l.growth_rate = t.number("growth_rate", l.growth_rate, "> 0");
  l.max_pressure = t.number("max_pressure", l.max_pressure, "> 1");
  l.max_collision_rate = t.number("max_collision_rate", l.max_collision_rate, "> 0");
  l.initial_fraction = t.number("initial_fraction", l.initial_fraction, "in (0, 0.45]");
  t.finish();
  return l;
}

AnalysisSettings read_analysis(const toml::table& table, const std::string& origin) {
  TableReader t(table, "analysis", origin);
  AnalysisSettings a;
  if (const toml::table* cap = t.table("capillary")) {
    TableReader c(*cap, "analysis.capillary", origin);
    a.capillary.surface_tension = c.number("surface_tension", a.capillary.surface_tension, "> 0");
    a.capillary.contact_angle = c.number("contact_angle", a.capillary.contact_angle, "in [0, 180]");
    a.capillary.pressure = c.number("pressure", a.capillary.pressure, "> 0");
    c.finish();
  }
  a.gap = t.optional_number("gap", ">= 0");
  if (const toml::table* inset = t.table("sensor_inset")) {
    TableReader s(*inset, "analysis.sensor_inset", origin);
    a.sensor_inset.wall = s.number("wall", a.sensor_inset.wall, ">= 0");
    a.sensor_inset.base = s.number("base", a.sensor_inset.base, ">= 0");
    a.sensor_inset.top = s.number("top", a.sensor_inset.top, ">= 0");
    s.finish();
  }
  a.parking_trials = static_cast<int>(t.integer("parking_trials", a.parking_trials, 1, 100000));
  t.finish();
  return a;
}

// Cross-section checks that need several sections at once.
void check_scene(const Scene& s, const toml::table& root, const std::string& origin) {
  TableReader r(root, "", origin);
  const double largest = s.largest_diameter();
  const double room =
      s.container.is_cylinder() ? s.container.diameter : s.container.size.minCoeff();
  if (largest >= room) {
    for (std::size_t k = 0; k < s.species.size(); ++k) {
      if (s.species[k].diameter.largest() >= room) {
        r.fail("species[" + std::to_string(k) + "].diameter", nullptr,
               "a bead of " + format_value(s.species[k].diameter.largest()) +
                   " m does not fit the container (" + format_value(room) + " m across)");
      }
    }
  }
  if (s.container.top() <= largest) {
    r.fail("container", nullptr,
           "is " + format_value(s.container.top()) + " m high, not more than the largest bead (" +
               format_value(largest) + " m)");
  }
}

// ---------------------------------------------------------------------------------------
// Overrides: `section.key=value`, the value read as TOML (bare words as strings).

void apply_override(toml::table& root, const std::string& override_text,
                    const std::string& origin) {
  const auto eq = override_text.find('=');
  const std::string where = origin + ": --set " + override_text;
  if (eq == std::string::npos || eq == 0) {
    throw InputError(where + ": expected section.key=value");
  }
  const std::string dotted = override_text.substr(0, eq);
  const std::string value_text = override_text.substr(eq + 1);
  std::vector<std::string> path;
  std::stringstream ss(dotted);
  for (std::string part; std::getline(ss, part, '.');) {
    if (part.empty()) throw InputError(where + ": empty key segment in '" + dotted + "'");
    path.push_back(part);
  }
  toml::table parsed;
  try {
    parsed = toml::parse("v = " + value_text);
  } catch (const toml::parse_error&) {
    // A bare word (box, hertz) is meant as a string.
    toml::table t;
    t.insert("v", value_text);
    parsed = std::move(t);
  }
  toml::table* table = &root;
  for (std::size_t k = 0; k + 1 < path.size(); ++k) {
    toml::node* next = table->get(path[k]);
    if (path[k] == "species" && next && next->is_array()) {
      // species.<name>.key addresses the species called <name>.
      toml::table* found = nullptr;
      for (auto& element : *next->as_array()) {
        auto* st = element.as_table();
        if (st && st->get("name") && st->get("name")->value<std::string>() == path[k + 1])
          found = st;
      }
      if (!found) throw InputError(where + ": no species named '" + path[k + 1] + "'");
      table = found;
      ++k;
      if (k + 1 >= path.size()) throw InputError(where + ": expected species.<name>.<key>=value");
      continue;
    }
    if (!next) {
      table->insert(path[k], toml::table{});
      next = table->get(path[k]);
    }
    if (!next->is_table()) throw InputError(where + ": '" + path[k] + "' is not a table");
    table = next->as_table();
  }
  table->insert_or_assign(path.back(), *parsed.get("v"));
}

toml::table parse_toml(std::string_view text, const std::string& origin) {
  try {
    return toml::parse(text, origin);
  } catch (const toml::parse_error& e) {
    throw InputError(origin + " (line " + std::to_string(e.source().begin.line) +
                     "): " + std::string(e.description()));
  }
}

Scene scene_from_table(const toml::table& root, const std::string& origin,
                       const std::string& default_name) {
  TableReader r(root, "", origin);
  Scene s;
  s.name = r.string("name", default_name);
  s.container = read_container(r);
  s.species = read_species(r);
  s.composition = read_composition(r, s.species, s.container);
  if (const toml::table* t = r.table("material")) s.material = read_material(*t, origin);
  if (const toml::table* t = r.table("dem")) s.dem = read_dem(*t, origin);
  if (const toml::table* t = r.table("deposition")) s.deposition = read_deposition(*t, origin);
  if (const toml::table* t = r.table("ls")) s.ls = read_ls(*t, origin);
  if (const toml::table* t = r.table("analysis")) s.analysis = read_analysis(*t, origin);
  r.finish();
  check_scene(s, root, origin);
  return s;
}

// ---------------------------------------------------------------------------------------
// Writing: one tree, two emitters (TOML for scene files, JSON for run.json). Numbers are
// written in shortest round-trip form, so text → Scene → text → Scene is exact.

struct Entry;
using Tree = std::vector<Entry>;
struct Entry {
  enum class Kind { Number, Integer, Text, Flag, Table, TableArray, NumberArray, FlagArray };
  Entry(std::string k, Kind kd) : key(std::move(k)), kind(kd) {}
  std::string key;
  Kind kind;
  double number = 0.0;
  std::int64_t integer = 0;
  std::string text;
  bool flag = false;
  Tree table;
  std::vector<Tree> tables;
  std::vector<double> numbers;
  std::vector<bool> flags;
};

Entry num(std::string k, double v) {
  Entry e(std::move(k), Entry::Kind::Number);
  e.number = v;
  return e;
}
Entry integer(std::string k, std::int64_t v) {
  Entry e(std::move(k), Entry::Kind::Integer);
  e.integer = v;
  return e;
}
Entry text(std::string k, std::string v) {
  Entry e(std::move(k), Entry::Kind::Text);
  e.text = std::move(v);
  return e;
}
Entry flag(std::string k, bool v) {
  Entry e(std::move(k), Entry::Kind::Flag);
  e.flag = v;
  return e;
}
Entry table(std::string k, Tree t) {
  Entry e(std::move(k), Entry::Kind::Table);
  e.table = std::move(t);
  return e;
}

std::string number_text(double v) {
  std::string s = format_value(v);
  // TOML and JSON both read "1660" as an integer; the reader accepts that for numbers, but a
  // ".0" keeps the type visible to anyone reading the file.
  if (s.find_first_of(".eEn") == std::string::npos) s += ".0";
  return s;
}

std::string quoted(const std::string& s) {
  std::string out = "\"";
  for (char c : s) {
    if (c == '"' || c == '\\') out += '\\';
    out += c;
  }
  return out + "\"";
}

Tree scene_tree(const Scene& s) {
  Tree root;
  root.push_back(text("name", s.name));
  Tree container;
  if (s.container.is_cylinder()) {
    container.push_back(text("shape", "cylinder"));
    container.push_back(num("diameter", s.container.diameter));
    container.push_back(num("height", s.container.height));
  } else {
    container.push_back(text("shape", "box"));
    Entry size("size", Entry::Kind::NumberArray);
    size.numbers = {s.container.size.x(), s.container.size.y(), s.container.size.z()};
    container.push_back(size);
    Entry periodic("periodic", Entry::Kind::FlagArray);
    periodic.flags = {s.container.periodic[0], s.container.periodic[1], s.container.periodic[2]};
    container.push_back(periodic);
  }
  root.push_back(table("container", container));
  Entry species("species", Entry::Kind::TableArray);
  for (const auto& sp : s.species) {
    Tree t;
    t.push_back(text("name", sp.name));
    t.push_back(num("density", sp.density));
    Tree d;
    switch (sp.diameter.kind) {
      case SizeDistribution::Kind::Fixed:
        d = {text("distribution", "fixed"), num("value", sp.diameter.value)};
        break;
      case SizeDistribution::Kind::Uniform:
        d = {text("distribution", "uniform"), num("min", sp.diameter.min),
             num("max", sp.diameter.max)};
        break;
      case SizeDistribution::Kind::Normal:
        d = {text("distribution", "normal"), num("mean", sp.diameter.mean),
             num("sd", sp.diameter.sd), num("min", sp.diameter.min), num("max", sp.diameter.max)};
        break;
    }
    t.push_back(table("diameter", d));
    species.tables.push_back(t);
  }
  root.push_back(species);
  Tree composition;
  Tree fractions;
  for (std::size_t k = 0; k < s.species.size(); ++k) {
    fractions.push_back(num(s.species[k].name, s.composition.volume_fractions[k]));
  }
  composition.push_back(table("volume_fractions", fractions));
  if (s.composition.count)
    composition.push_back(integer("count", static_cast<std::int64_t>(*s.composition.count)));
  if (s.composition.fill_height)
    composition.push_back(num("fill_height", *s.composition.fill_height));
  root.push_back(table("composition", composition));
  if (s.material) {
    const Material& m = *s.material;
    root.push_back(table(
        "material",
        {text("normal_model", m.normal_model == Material::NormalModel::Hertz ? "hertz" : "linear"),
         num("youngs_modulus", m.youngs_modulus), num("poisson_ratio", m.poisson_ratio),
         num("stiffness", m.stiffness), num("restitution", m.restitution),
         num("friction", m.friction), num("wall_friction", m.wall_friction),
         num("rolling_friction", m.rolling_friction), num("cohesion", m.cohesion)}));
  }
  const DemSettings& d = s.dem;
  root.push_back(table(
      "dem",
      {num("dt_factor", d.dt_factor), num("settle_speed", d.settle_speed),
       num("max_time", d.max_time), flag("allow_unstable", d.allow_unstable),
       num("insert_speed", d.insert_speed), num("insert_speed_spread", d.insert_speed_spread),
       num("skin", d.skin), num("settle_window", d.settle_window), num("gravity", d.gravity)}));
  root.push_back(table("deposition", {integer("trials", s.deposition.trials),
                                      integer("max_rolls", s.deposition.max_rolls)}));
  root.push_back(
      table("ls", {text("boundary", s.ls.boundary == LsSettings::Boundary::Container ? "container"
                                                                                     : "periodic"),
                   num("growth_rate", s.ls.growth_rate), num("max_pressure", s.ls.max_pressure),
                   num("max_collision_rate", s.ls.max_collision_rate),
                   num("initial_fraction", s.ls.initial_fraction)}));
  const AnalysisSettings& a = s.analysis;
  Tree analysis{table("capillary", {num("surface_tension", a.capillary.surface_tension),
                                    num("contact_angle", a.capillary.contact_angle),
                                    num("pressure", a.capillary.pressure)})};
  if (a.gap) analysis.push_back(num("gap", *a.gap));
  analysis.push_back(
      table("sensor_inset", {num("wall", a.sensor_inset.wall), num("base", a.sensor_inset.base),
                             num("top", a.sensor_inset.top)}));
  analysis.push_back(integer("parking_trials", a.parking_trials));
  root.push_back(table("analysis", analysis));
  return root;
}

std::string inline_value(const Entry& e);

std::string inline_table(const Tree& t, bool json) {
  std::string out = "{ ";
  for (std::size_t k = 0; k < t.size(); ++k) {
    if (k) out += ", ";
    out += json ? quoted(t[k].key) + ": " : t[k].key + " = ";
    out += t[k].kind == Entry::Kind::Table ? inline_table(t[k].table, json) : inline_value(t[k]);
  }
  return out + " }";
}

std::string inline_value(const Entry& e) {
  switch (e.kind) {
    case Entry::Kind::Number:
      return number_text(e.number);
    case Entry::Kind::Integer:
      return std::to_string(e.integer);
    case Entry::Kind::Text:
      return quoted(e.text);
    case Entry::Kind::Flag:
      return e.flag ? "true" : "false";
    case Entry::Kind::NumberArray: {
      std::string out = "[";
      for (std::size_t k = 0; k < e.numbers.size(); ++k)
        out += (k ? ", " : "") + number_text(e.numbers[k]);
      return out + "]";
    }
    case Entry::Kind::FlagArray: {
      std::string out = "[";
      for (std::size_t k = 0; k < e.flags.size(); ++k)
        out += std::string(k ? ", " : "") + (e.flags[k] ? "true" : "false");
      return out + "]";
    }
    case Entry::Kind::Table:
    case Entry::Kind::TableArray:
      break;
  }
  return "";
}

void emit_toml_table(const Tree& t, const std::string& header, std::string& out) {
  if (!header.empty()) out += "\n" + header + "\n";
  for (const auto& e : t) {
    if (e.kind == Entry::Kind::Table || e.kind == Entry::Kind::TableArray) continue;
    out += e.key + " = " + inline_value(e) + "\n";
  }
  for (const auto& e : t) {
    // One level of tables as sections; deeper ones (a species' diameter) inline.
    if (e.kind == Entry::Kind::Table) {
      if (header.empty()) {
        emit_toml_table(e.table, "[" + e.key + "]", out);
      } else {
        out += e.key + " = " + inline_table(e.table, false) + "\n";
      }
    }
  }
  for (const auto& e : t) {
    if (e.kind != Entry::Kind::TableArray) continue;
    for (const auto& element : e.tables) {
      out += "\n[[" + e.key + "]]\n";
      for (const auto& f : element) {
        out += f.key + " = " +
               (f.kind == Entry::Kind::Table ? inline_table(f.table, false) : inline_value(f)) +
               "\n";
      }
    }
  }
}

std::string emit_json(const Tree& t) {
  std::string out = "{";
  for (std::size_t k = 0; k < t.size(); ++k) {
    const Entry& e = t[k];
    out += (k ? ", " : "") + quoted(e.key) + ": ";
    if (e.kind == Entry::Kind::Table) {
      out += emit_json(e.table);
    } else if (e.kind == Entry::Kind::TableArray) {
      out += "[";
      for (std::size_t j = 0; j < e.tables.size(); ++j)
        out += (j ? ", " : "") + emit_json(e.tables[j]);
      out += "]";
    } else {
      out += inline_value(e);
    }
  }
  return out + "}";
}

}  // namespace

Scene parse_scene(std::string_view text, const std::string& origin,
                  const std::vector<std::string>& overrides) {
  toml::table root = parse_toml(text, origin);
  for (const auto& o : overrides) apply_override(root, o, origin);
  std::string stem = origin;
  if (const auto slash = stem.find_last_of('/'); slash != std::string::npos)
    stem = stem.substr(slash + 1);
  if (const auto dot = stem.rfind(".toml"); dot != std::string::npos) stem = stem.substr(0, dot);
  return scene_from_table(root, origin, stem);
}

Scene load_scene(const std::filesystem::path& path, const std::vector<std::string>& overrides) {
  std::ifstream in(path, std::ios::binary);
  if (!in || std::filesystem::is_directory(path)) {
    throw InputError(path.string() + ": cannot open the scene file");
  }
  std::stringstream buffer;
  buffer << in.rdbuf();
  return parse_scene(buffer.str(), path.string(), overrides);
}

std::string scene_to_toml(const Scene& scene) {
  std::string out = "# beadpack scene, every default filled in\n";
  emit_toml_table(scene_tree(scene), "", out);
  return out;
}

std::string scene_to_json(const Scene& scene) { return emit_json(scene_tree(scene)); }

}  // namespace beadpack
