// Copyright (c) 2026 the beadpack authors
// SPDX-License-Identifier: MIT
#include "io/RunJson.hpp"

#include "core/Version.hpp"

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
  j["scene"] = scene_to_json(scene);
  return j;
}

}  // namespace beadpack
