// Copyright (c) 2026 the beadpack authors
// SPDX-License-Identifier: MIT
#include "support/Files.hpp"

#include <cstdlib>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <system_error>

namespace beadpack::test::files {

TempDir::TempDir() {
  std::string pattern = (std::filesystem::temp_directory_path() / "beadpack-test-XXXXXX").string();
  if (::mkdtemp(pattern.data()) == nullptr) {
    throw std::runtime_error("cannot create a temporary folder from '" + pattern + "'");
  }
  m_path = pattern;
}

TempDir::~TempDir() {
  std::error_code ignored;
  std::filesystem::remove_all(m_path, ignored);
}

void write_text(const std::filesystem::path& path, std::string_view content) {
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out.write(content.data(), static_cast<std::streamsize>(content.size()));
  if (!out) throw std::runtime_error("cannot write '" + path.string() + "'");
}

std::string read_text(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error("cannot read '" + path.string() + "'");
  std::ostringstream buffer;
  buffer << in.rdbuf();
  return buffer.str();
}

std::filesystem::path data_file(const std::string& name) {
  const auto path = std::filesystem::path(BEADPACK_SOURCE_DIR) / "tests" / "data" / name;
  if (!std::filesystem::is_regular_file(path)) {
    throw std::runtime_error("test data '" + path.string() + "' is missing");
  }
  return path;
}

}  // namespace beadpack::test::files
