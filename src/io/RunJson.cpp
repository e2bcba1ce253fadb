// Copyright (c) 2026 the beadpack authors
// SPDX-License-Identifier: MIT
#include "io/RunJson.hpp"

#include "core/Errors.hpp"
#include "core/Version.hpp"
#include "scene/SceneFile.hpp"

namespace beadpack {

nlohmann::json run_json(const RunInfo& info, const Scene& scene, std::uint64_t seed,
                        std::size_t particles) {
  nlohmann::json j;
  j["method"] = info.method;
  j["seed"] = seed;
  j["revision"] = std::string(git_revision());
  j["version"] = std::string(version());
  j["wall_s"] = info.wall_s;
  j["particles"] = particles;
  j["packing_fraction"] = info.packing_fraction;
  j["max_overlap_rel"] = info.max_overlap_rel;
  j["particles_lost"] = info.particles_lost;
  for (const auto& figure : info.figures) {
    std::visit([&](const auto& value) { j[figure.key] = value; }, figure.value);
  }
  j["scene"] = nlohmann::json::parse(scene_to_json(scene));
  return j;
}

namespace {

// JSON → TOML text of the same tables: scene/ stays the one place that reads scenes.
std::string toml_value(const nlohmann::json& v, const std::string& origin);

std::string toml_inline_table(const nlohmann::json& object, const std::string& origin) {
  std::string out = "{ ";
  bool first = true;
  for (const auto& [key, value] : object.items()) {
    out += (first ? "" : ", ") + nlohmann::json(key).dump() + " = " + toml_value(value, origin);
    first = false;
  }
  return out + " }";
}

std::string toml_value(const nlohmann::json& v, const std::string& origin) {
  if (v.is_object()) return toml_inline_table(v, origin);
  if (v.is_array()) {
    std::string out = "[";
    for (std::size_t k = 0; k < v.size(); ++k) out += (k ? ", " : "") + toml_value(v[k], origin);
    return out + "]";
  }
  if (v.is_number_float()) {
    std::string s = format_value(v.get<double>());
    if (s.find_first_of(".eEn") == std::string::npos) s += ".0";
    return s;
  }
  if (v.is_number() || v.is_boolean() || v.is_string()) return v.dump();
  throw InputError(origin + ": the scene holds a value TOML cannot express (" + v.dump() + ")");
}

}  // namespace

Scene scene_from_json(const nlohmann::json& scene_json, const std::string& origin) {
  if (!scene_json.is_object()) throw InputError(origin + ": \"scene\" is not an object");
  std::string text;
  for (const auto& [key, value] : scene_json.items()) {
    if (value.is_array() && !value.empty() && value.front().is_object()) {
      for (const auto& element : value) {
        text += "[[" + key + "]]\n";
        for (const auto& [k, v] : element.items())
          text += nlohmann::json(k).dump() + " = " + toml_value(v, origin) + "\n";
      }
    } else {
      text += nlohmann::json(key).dump() + " = " + toml_value(value, origin) + "\n";
    }
  }
  return parse_scene(text, origin);
}

}  // namespace beadpack
