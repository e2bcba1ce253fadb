// Copyright (c) 2026 the beadpack authors
// SPDX-License-Identifier: MIT
#pragma once

#include <filesystem>
#include <string>
#include <string_view>

// In their own namespace: support/Process.hpp declares helpers of the same names in
// beadpack::test, and every support file is linked into every test binary.
namespace beadpack::test::files {

/// A fresh folder under the system temporary folder, removed with everything in it when the
/// object goes out of scope, so tests never write into the source tree or collide.
class TempDir {
 public:
  TempDir();
  ~TempDir();
  TempDir(const TempDir&) = delete;
  TempDir& operator=(const TempDir&) = delete;

  const std::filesystem::path& path() const { return m_path; }
  /// path() / name.
  std::filesystem::path operator/(const std::filesystem::path& name) const { return m_path / name; }

 private:
  std::filesystem::path m_path;
};

/// Writes `content` to `path` byte for byte (no atomic rename: test set-up only).
void write_text(const std::filesystem::path& path, std::string_view content);
/// The whole file; throws std::runtime_error when it cannot be read.
std::string read_text(const std::filesystem::path& path);
/// A file of tests/data (its README.md says where each comes from); throws
/// std::runtime_error when it is not there, so a test never passes without its data.
std::filesystem::path data_file(const std::string& name);

}  // namespace beadpack::test::files
