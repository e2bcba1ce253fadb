// Copyright (c) 2026 the beadpack authors
// SPDX-License-Identifier: MIT
#include <omp.h>

#include <iostream>
#include <memory>
#include <string>
#include <vector>

#include "app/Commands.hpp"
#include "app/RunPipeline.hpp"
#include "app/TerminalProgress.hpp"
#include "core/Errors.hpp"
#include "io/PackingFile.hpp"
#include "scene/SceneFile.hpp"

namespace beadpack::app {

namespace {
struct RunArgs {
  std::string scene;
  std::string method = "dem";
  std::uint64_t seed = 1;
  std::string out;
  std::vector<std::string> overrides;
  std::string resume;
  std::string from;
  int threads = 0;
  bool quiet = false;
};

int run_command(const RunArgs& args) {
  if (!args.resume.empty()) {
    throw InputError("--resume " + args.resume + ": checkpoint and resume are not built yet");
  }
  if (args.scene.empty()) throw InputError("run: give a SCENE.toml");
  const Scene scene = load_scene(args.scene, args.overrides);
  const Method method = parse_method(args.method);
  if (args.threads > 0) omp_set_num_threads(args.threads);
  RunOptions options;
  Packing start;
  if (!args.from.empty()) {
    if (method != Method::Ls) throw InputError("--from " + args.from + ": only --method ls starts from a packing");
    start = read_packing_file(args.from);
    start.container = scene.container;
    options.start = &start;
  }
  const std::string out = args.out.empty() ? "runs/" + scene.name + "-" + args.method + "-" + std::to_string(args.seed)
                                           : args.out;
  auto progress = make_progress(args.quiet);
  const RunOutcome outcome = run_and_analyze(scene, method, args.seed, *progress, out, options);
  if (!args.quiet) {
    const auto& info = outcome.result.info;
    std::cerr << args.method << ": " << outcome.result.packing.size() << " particles, phi "
              << info.packing_fraction << ", " << info.wall_s << " s wall -> " << out << "/\n";
  }
  return 0;
}
}  // namespace

void add_run_command(CLI::App& cli, Action& chosen) {
  auto* cmd = cli.add_subcommand("run", "Pack a scene with one method and analyse the packing");
  auto args = std::make_shared<RunArgs>();
  cmd->add_option("SCENE", args->scene, "Scene file (TOML)");
  cmd->add_option("--method", args->method, "dem | deposition | ls")
      ->check(CLI::IsMember({"dem", "deposition", "ls"}));
  cmd->add_option("--seed", args->seed, "Seed of the run (one seed, sub-streams per purpose)");
  cmd->add_option("--out", args->out, "Output folder (default runs/<scene>-<method>-<seed>)");
  cmd->add_option("--set", args->overrides, "Override a scene key: section.key=value (repeatable)");
  cmd->add_option("--resume", args->resume, "Continue an interrupted run from its checkpoint folder");
  cmd->add_option("--from", args->from, "ls: start from this packing file instead of at random");
  cmd->add_option("--threads", args->threads, "OpenMP threads (default: all cores)")->check(CLI::Range(1, 256));
  cmd->add_flag("--quiet", args->quiet, "No progress or summary on stderr");
  cmd->callback([&chosen, args] { chosen = [args] { return run_command(*args); }; });
}

}  // namespace beadpack::app
