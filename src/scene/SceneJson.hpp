// Copyright (c) 2026 the beadpack authors
// SPDX-License-Identifier: MIT
#pragma once

#include <nlohmann/json.hpp>
#include <string>

#include "scene/Scene.hpp"

namespace beadpack {

/// The scene as JSON (the tables and keys of a scene file, every default filled in), as
/// run.json and the compare and sweep summaries embed it. Numbers in shortest round-trip form.
nlohmann::json scene_to_json(const Scene& scene);

/// A scene embedded in JSON (run.json's "scene"), read and validated by the same reader as a
/// scene file; `origin` names it in messages.
Scene scene_from_json(const nlohmann::json& scene_json, const std::string& origin);

}  // namespace beadpack
