// Copyright (c) 2026 the beadpack authors
// SPDX-License-Identifier: MIT
#include "core/Errors.hpp"

#include <charconv>

namespace beadpack {

std::string format_value(double value) {
  char buffer[64];
  const auto result = std::to_chars(buffer, buffer + sizeof buffer, value);
  return std::string(buffer, result.ptr);
}

}  // namespace beadpack
