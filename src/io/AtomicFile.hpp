// Copyright (c) 2026 the beadpack authors
// SPDX-License-Identifier: MIT
#pragma once

#include <filesystem>
#include <string_view>

namespace beadpack {

/// Writes `content` to `path` through a temporary file in the same folder and a rename, so
/// that an interrupted run never leaves a half-written result. Throws std::runtime_error
/// (naming the path) when the folder cannot be written.
void write_file_atomic(const std::filesystem::path& path, std::string_view content);

/// Creates `dir` (and parents) or throws InputError naming it.
void ensure_directory(const std::filesystem::path& dir);

}  // namespace beadpack
