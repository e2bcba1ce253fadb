// Copyright (c) 2026 the beadpack authors
// SPDX-License-Identifier: MIT
#include <memory>
#include <string>

#include "app/Commands.hpp"
#include "core/Errors.hpp"

namespace beadpack::app {

void add_sweep_command(CLI::App& cli, Action& chosen) {
  auto* cmd = cli.add_subcommand("sweep", "Run a parameter sweep described by a sweep file");
  auto sweep = std::make_shared<std::string>();
  auto out = std::make_shared<std::string>("sweep");
  cmd->add_option("SWEEP", *sweep, "Sweep file (TOML)")->required();
  cmd->add_option("--out", *out, "Output folder");
  cmd->callback([&chosen] {
    chosen = []() -> int { throw InputError("'beadpack sweep' is not built yet"); };
  });
}

}  // namespace beadpack::app
