// Copyright (c) 2026 the beadpack authors
// SPDX-License-Identifier: MIT
#include <memory>
#include <string>

#include "app/Commands.hpp"
#include "core/Errors.hpp"

namespace beadpack::app {

void add_compare_command(CLI::App& cli, Action& chosen) {
  auto* cmd = cli.add_subcommand("compare", "Run several methods over several seeds and compare");
  auto scene = std::make_shared<std::string>();
  auto methods = std::make_shared<std::string>("dem,deposition,ls");
  auto seeds = std::make_shared<int>(5);
  auto out = std::make_shared<std::string>("compare");
  cmd->add_option("SCENE", *scene, "Scene file")->required();
  cmd->add_option("--methods", *methods, "Comma-separated methods");
  cmd->add_option("--seeds", *seeds, "Independent seeds per method")->check(CLI::PositiveNumber);
  cmd->add_option("--out", *out, "Output folder");
  cmd->callback([&chosen] {
    chosen = []() -> int { throw InputError("'beadpack compare' is not built yet"); };
  });
}

}  // namespace beadpack::app
