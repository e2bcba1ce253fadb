// Copyright (c) 2026 the beadpack authors
// SPDX-License-Identifier: MIT
#pragma once

#include <stdexcept>
#include <string>

namespace beadpack {

/// Bad input from a user: a scene, a packing file, a flag. The message names the file, the
/// key or line, the value and what is allowed. The command line turns it into exit code 2.
class InputError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// A run that could not reach a physical result (a particle lost, max_time reached, an
/// overlap beyond round-off). The command line turns it into exit code 1.
class RunError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// Formats a double the way messages quote values: shortest round-trip form.
std::string format_value(double value);

}  // namespace beadpack
