// Copyright (c) 2026 the beadpack authors
// SPDX-License-Identifier: MIT
#pragma once

#include <cstdint>
#include <nlohmann/json.hpp>
#include <string>

#include "packers/Packer.hpp"
#include "scene/Scene.hpp"

namespace beadpack {

/// run.json (DESIGN.md "run.json"): method, seed, revision, wall_s, particles,
/// packing_fraction, max_overlap_rel, particles_lost, the method's figures, and the resolved
/// scene with every default filled in.
nlohmann::json run_json(const RunInfo& info, const Scene& scene, std::uint64_t seed,
                        std::size_t particles);

/// The scene embedded in a run.json (or any JSON holding the scene tables), parsed back and
/// validated like a scene file; `origin` names it in messages.
Scene scene_from_json(const nlohmann::json& scene_json, const std::string& origin);

}  // namespace beadpack
