// Copyright (c) 2026 the beadpack authors
// SPDX-License-Identifier: MIT
#pragma once

#include <chrono>
#include <filesystem>
#include <string>

#include "io/Checkpoint.hpp"
#include "packers/Packer.hpp"

namespace beadpack::app {

/// The checkpoints of one `beadpack run`: DIR/checkpoint.bin (io/Checkpoint.hpp), written
/// when SIGINT or SIGTERM comes (then the run stops: Interrupted, exit 128 + signal) and,
/// with `every_s` > 0, each time that many wall seconds have passed since the start or the
/// last one. While the packer runs with one, a signal only sets the interrupt flag
/// (run_and_analyze holds an OutputGuard) and the packer saves at its next chunk boundary.
class RunCheckpoints final : public Checkpointing {
 public:
  /// `identity`: the build, method, seed and scene every checkpoint carries; `resume`: the
  /// command the interrupt message names to continue (empty: resume_command(dir)).
  RunCheckpoints(std::filesystem::path dir, Checkpoint identity, double every_s,
                 std::string resume = {});

  bool due() override;
  void save(std::string state) override;

  std::filesystem::path path() const { return m_dir / checkpoint_file_name; }
  int saved() const { return m_saved; }

 private:
  using Clock = std::chrono::steady_clock;
  std::filesystem::path m_dir;
  Checkpoint m_identity;
  std::string m_resume;
  Clock::duration m_every{};
  Clock::time_point m_next;
  int m_saved = 0;
};

/// The command that resumes the run of folder `dir`.
std::string resume_command(const std::filesystem::path& dir);

}  // namespace beadpack::app
