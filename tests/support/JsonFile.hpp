// Copyright (c) 2026 the beadpack authors
// SPDX-License-Identifier: MIT
#pragma once

#include <filesystem>
#include <nlohmann/json.hpp>

#include "support/Files.hpp"

namespace beadpack::test::files {

/// A JSON file (report.json, sweep.json, ...) parsed; a parse error fails the test.
inline nlohmann::json read_json(const std::filesystem::path& path) {
  return nlohmann::json::parse(read_text(path));
}

}  // namespace beadpack::test::files
