// Copyright (c) 2026 the beadpack authors
// SPDX-License-Identifier: MIT
#include <memory>
#include <string>

#include "app/Commands.hpp"
#include "core/Errors.hpp"

namespace beadpack::app {

namespace {
struct AnalyzeArgs {
  std::string packing;
  std::string scene;
  std::string container;
  double gap = -1.0;
  std::string out;
};
}  // namespace

void add_analyze_command(CLI::App& cli, Action& chosen) {
  auto* cmd = cli.add_subcommand("analyze", "Analyse a packing file (CSV or LAMMPS/LIGGGHTS dump)");
  auto args = std::make_shared<AnalyzeArgs>();
  cmd->add_option("PACKING", args->packing, "packing.csv or a LAMMPS/LIGGGHTS dump")->required();
  cmd->add_option("--scene", args->scene, "Scene file giving the container and analysis settings");
  cmd->add_option("--container", args->container, "cylinder:D,H or box:LX,LY,LZ (metres)");
  cmd->add_option("--gap", args->gap, "Contact gap, metres (overrides the scene)");
  cmd->add_option("--out", args->out, "Write report.json here");
  cmd->callback([&chosen, args] {
    chosen = [args]() -> int { throw InputError("'beadpack analyze' is not built yet"); };
  });
}

}  // namespace beadpack::app
