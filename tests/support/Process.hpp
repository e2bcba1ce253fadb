// Copyright (c) 2026 the beadpack authors
// SPDX-License-Identifier: MIT
#pragma once

#include <string>
#include <vector>

namespace beadpack::test {

/// What a finished command printed and returned.
struct CommandResult {
  int exit_code = -1;
  std::string out;
  std::string err;
};

/// Runs the built `beadpack` with `args` (no shell: arguments are passed as they are), stdin
/// closed, stdout and stderr captured.
CommandResult run_beadpack(const std::vector<std::string>& args);

}  // namespace beadpack::test
