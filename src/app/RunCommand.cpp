// Copyright (c) 2026 the beadpack authors
// SPDX-License-Identifier: MIT
#include <omp.h>

#include <filesystem>
#include <functional>
#include <iostream>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "app/Commands.hpp"
#include "app/RunCheckpoints.hpp"
#include "app/RunPipeline.hpp"
#include "app/StartPacking.hpp"
#include "app/TerminalProgress.hpp"
#include "core/Errors.hpp"
#include "core/Interrupt.hpp"
#include "io/Checkpoint.hpp"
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
  double checkpoint_every = 0.0;
  bool method_given = false;
  bool seed_given = false;
  std::string from;
  int threads = 0;
  bool quiet = false;
};

// The checkpoint of `args.resume`, checked against whatever else the command line says of
// the run (InputError when it names another scene, method, seed or folder).
Checkpoint checkpoint_to_resume(const RunArgs& args) {
  const std::filesystem::path dir = args.resume;
  const std::string where = "--resume " + args.resume;
  Checkpoint checkpoint;
  try {
    checkpoint = read_checkpoint(dir / checkpoint_file_name);
  } catch (const InputError& e) {
    throw InputError(where + ": " + e.what());
  }
  if (args.method_given && args.method != checkpoint.method) {
    throw InputError(where + ": the checkpoint is of --method " + checkpoint.method + ", not " +
                     args.method + " (leave --method out)");
  }
  if (args.seed_given && args.seed != checkpoint.seed) {
    throw InputError(where + ": the checkpoint is of --seed " + std::to_string(checkpoint.seed) +
                     ", not " + std::to_string(args.seed) + " (leave --seed out)");
  }
  if (!args.scene.empty()) {
    if (scene_to_toml(load_scene(args.scene, args.overrides)) != checkpoint.scene_toml) {
      throw InputError(where + ": the checkpoint is of another scene than " + args.scene +
                       (args.overrides.empty() ? "" : " with its --set") +
                       " (leave SCENE out: the checkpoint holds its scene)");
    }
  } else if (!args.overrides.empty()) {
    throw InputError(where + ": --set needs SCENE (the checkpoint holds its scene)");
  }
  if (!args.from.empty())
    throw InputError(where + ": --from does not apply (the checkpoint holds the run's state)");
  if (!args.out.empty() &&
      std::filesystem::path(args.out).lexically_normal() != dir.lexically_normal()) {
    throw InputError(where + ": a resumed run writes into the checkpoint's folder, not --out " +
                     args.out);
  }
  return checkpoint;
}

int run_command(const RunArgs& args) {
  std::optional<Checkpoint> resumed;
  if (!args.resume.empty()) resumed = checkpoint_to_resume(args);
  if (!resumed && args.scene.empty()) throw InputError("run: give a SCENE.toml");
  const Scene scene =
      resumed ? parse_scene(resumed->scene_toml, args.resume + "/" + checkpoint_file_name)
              : load_scene(args.scene, args.overrides);
  const Method method = parse_method(resumed ? resumed->method : args.method);
  const std::uint64_t seed = resumed ? resumed->seed : args.seed;
  const std::string method_text(method_name(method));
  if (args.threads > 0) omp_set_num_threads(args.threads);
  RunOptions options;
  if (resumed) options.resume_state = resumed->state;
  Packing start;
  if (!args.from.empty()) {
    if (method != Method::Ls)
      throw InputError("--from " + args.from + ": only --method ls starts from a packing");
    start = read_start_packing(args.from, scene);
    check_start_count(start, scene, "--from " + args.from);
    options.start = std::cref(start);
  }
  try {
    check_runnable(scene, method, options);
  } catch (const InputError& e) {
    throw InputError((resumed ? args.resume : args.scene) + ": " + e.what());
  }
  const std::string out =
      resumed            ? args.resume
      : args.out.empty() ? "runs/" + scene.name + "-" + method_text + "-" + std::to_string(seed)
                         : args.out;
  set_interrupt_message(resumed ? "beadpack: interrupted; " + out + "/" + checkpoint_file_name +
                                      " is as it was; continue with: " + resume_command(out)
                                : "beadpack: interrupted; nothing written to " + out);
  Checkpoint identity;
  identity.method = method_text;
  identity.seed = seed;
  identity.scene_toml = resumed ? resumed->scene_toml : scene_to_toml(scene);
  RunCheckpoints checkpoints(out, std::move(identity), args.checkpoint_every);
  options.checkpoint = &checkpoints;
  auto progress = make_progress(args.quiet);
  const RunOutcome outcome = run_and_analyze(scene, method, seed, *progress, out, options);
  // The run is whole: its checkpoint would only resume what is done.
  std::error_code ignored;
  std::filesystem::remove(checkpoints.path(), ignored);
  // Not progress: said with --quiet too.
  if (const auto it = outcome.report.find("warnings"); it != outcome.report.end()) {
    for (const auto& warning : *it)
      std::cerr << "beadpack: warning: " << warning.get<std::string>() << "\n";
  }
  if (!args.quiet) {
    const auto& info = outcome.result.info;
    std::cerr << method_text << ": " << outcome.result.packing.size() << " particles, phi "
              << info.packing_fraction << ", " << info.wall_s << " s wall -> " << out << "/\n";
  }
  return 0;
}
}  // namespace

void add_run_command(CLI::App& cli, Action& chosen) {
  auto* cmd = cli.add_subcommand("run", "Pack a scene with one method and analyse the packing");
  auto args = std::make_shared<RunArgs>();
  cmd->add_option("SCENE", args->scene, "Scene file (TOML)");
  std::vector<std::string> method_names;
  for (const auto& [method, name] : beadpack::methods) method_names.emplace_back(name);
  cmd->add_option("--method", args->method, names_of(beadpack::methods, " | "))
      ->check(CLI::IsMember(method_names));
  cmd->add_option("--seed", args->seed, "Seed of the run (one seed, sub-streams per purpose)")
      ->check(seed_value);
  cmd->add_option("--out", args->out, "Output folder (default runs/<scene>-<method>-<seed>)");
  cmd->add_option("--set", args->overrides, "Override a scene key: section.key=value (repeatable)");
  cmd->add_option("--resume", args->resume,
                  "Continue an interrupted run from DIR/checkpoint.bin (SCENE, --method and "
                  "--seed come from it)");
  cmd->add_option("--checkpoint-every", args->checkpoint_every,
                  "Also write the checkpoint every SECONDS of wall time (SIGINT/SIGTERM always "
                  "write one)")
      ->check(CLI::PositiveNumber);
  cmd->add_option("--from", args->from,
                  "ls: start from this packing (CSV, or a LAMMPS dump, whose box a periodic run "
                  "keeps) instead of at random");
  cmd->add_option("--threads", args->threads, "OpenMP threads (default: all cores)")
      ->check(CLI::Range(1, 256));
  cmd->add_flag("--quiet", args->quiet, "No progress or summary on stderr");
  cmd->callback([&chosen, args, cmd] {
    args->method_given = cmd->count("--method") > 0;
    args->seed_given = cmd->count("--seed") > 0;
    chosen = [args] { return run_command(*args); };
  });
}

}  // namespace beadpack::app
