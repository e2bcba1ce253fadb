// Copyright (c) 2026 the beadpack authors
// SPDX-License-Identifier: MIT
#include <memory>
#include <string>

#include "app/Commands.hpp"
#include "core/Errors.hpp"

namespace beadpack::app {

void add_run_command(CLI::App& cli, Action& chosen) {
  auto* cmd = cli.add_subcommand("run", "Pack a scene with one method and analyse the packing");
  cmd->callback([&chosen] {
    chosen = []() -> int { throw InputError("'beadpack run' is not built yet"); };
  });
}

}  // namespace beadpack::app
