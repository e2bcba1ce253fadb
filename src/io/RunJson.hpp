// Copyright (c) 2026 the beadpack authors
// SPDX-License-Identifier: MIT
#pragma once

#include <cstdint>
#include <nlohmann/json.hpp>
#include <string>

#include "packers/Packer.hpp"
#include "scene/Scene.hpp"
#include "scene/SceneJson.hpp"  // scene_from_json reads run.json's "scene" back

namespace beadpack {

/// run.json (DESIGN.md "run.json"): method, seed, revision, wall_s, particles,
/// packing_fraction, max_overlap_rel, particles_lost, the method's figures, and the resolved
/// scene with every default filled in.
nlohmann::json run_json(const RunInfo& info, const Scene& scene, std::uint64_t seed,
                        std::size_t particles);

}  // namespace beadpack
