// Copyright (c) 2026 the beadpack authors
// SPDX-License-Identifier: MIT
#include <string>
#include <vector>

#include "app/Bench.hpp"
#include "app/Commands.hpp"
#include "core/Errors.hpp"

namespace beadpack::app {

void add_bench_command(CLI::App& cli, Action& chosen) {
  auto* cmd = cli.add_subcommand("bench", "Measure speed: dem, deposition, ls, analysis or all");
  auto what = std::make_shared<std::string>("all");
  auto options = std::make_shared<BenchOptions>();
  cmd->add_option("what", *what, "dem | deposition | ls | analysis | all")
      ->check(CLI::IsMember({"dem", "deposition", "ls", "analysis", "all"}));
  cmd->add_flag("--quick", options->quick, "Small sizes only (a smoke run)");
  cmd->add_flag("--quiet", options->quiet, "No progress on stderr");
  cmd->add_option("--threads", options->threads, "OpenMP threads")->check(CLI::Range(1, 256));
  cmd->add_option("--out", options->out, "Also write the figures as JSON to this file");
  cmd->add_option("--scene", options->scenes, "Scene file(s) to bench instead of the defaults");
  cmd->callback([&chosen, what, options] {
    chosen = [what, options] {
      const std::string w = *what;
      if (w == "dem") return bench_dem(*options);
      if (w == "deposition") return bench_deposition(*options);
      if (w == "ls") return bench_ls(*options);
      if (w == "analysis") return bench_analysis(*options);
      int worst = 0;
      for (auto* bench : {bench_deposition, bench_ls, bench_analysis, bench_dem}) {
        try {
          worst = std::max(worst, bench(*options));
        } catch (const InputError& e) {
          std::cout << "(skipped: " << e.what() << ")\n";
        }
      }
      return worst;
    };
  });
}

}  // namespace beadpack::app
