// Copyright (c) 2026 the beadpack authors
// SPDX-License-Identifier: MIT
#pragma once

#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

#include "scene/Scene.hpp"

namespace beadpack {

/// Reads a scene file (TOML, keys of DESIGN.md "Scene file") and validates it (validate).
/// `overrides` are `section.key=value` strings (`--set`), applied before validation and validated
/// the same way. Throws InputError naming the file, the key (and line), the value and what is
/// allowed.
Scene load_scene(const std::filesystem::path& path, const std::vector<std::string>& overrides = {});

/// The same from text; `origin` names it in messages.
Scene parse_scene(std::string_view text, const std::string& origin,
                  const std::vector<std::string>& overrides = {});

/// The scene as TOML with every default filled in; parse_scene of it gives the same Scene
/// (JSON: scene/SceneJson.hpp).
std::string scene_to_toml(const Scene& scene);

}  // namespace beadpack
