// Copyright (c) 2026 the beadpack authors
// SPDX-License-Identifier: MIT
#include <memory>
#include <string>

#include "app/Commands.hpp"
#include "core/Errors.hpp"

namespace beadpack::app {

void add_regress_command(CLI::App& cli, Action& chosen) {
  auto* cmd = cli.add_subcommand("regress", "Test a set of reports against reference statistics");
  auto results = std::make_shared<std::string>();
  auto reference = std::make_shared<std::string>();
  auto alpha = std::make_shared<double>(0.01);
  auto write_reference = std::make_shared<bool>(false);
  cmd->add_option("RESULTS", *results, "Folder of run folders (each with report.json)")->required();
  cmd->add_option("--reference", *reference, "Reference statistics (REF.json)")->required();
  cmd->add_option("--alpha", *alpha, "Significance level")->check(CLI::Range(0.0, 1.0));
  cmd->add_flag("--write-reference", *write_reference, "Write REF.json from RESULTS instead");
  cmd->callback([&chosen] {
    chosen = []() -> int { throw InputError("'beadpack regress' is not built yet"); };
  });
}

}  // namespace beadpack::app
