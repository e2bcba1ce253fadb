// Copyright (c) 2026 the beadpack authors
// SPDX-License-Identifier: MIT
#pragma once

#include <chrono>
#include <memory>

#include "core/Progress.hpp"

namespace beadpack::app {

/// One self-overwriting status line on stderr (phase, done/total, simulated time, max speed,
/// rate, ETA), redrawn at most 5 times a second.
class TerminalProgress final : public Progress {
 public:
  void update(const ProgressState& state) override;
  void finish() override;

 private:
  std::chrono::steady_clock::time_point m_last{};
  bool m_drawn = false;
};

/// Terminal progress when stderr is a terminal and not `quiet`, else silence.
std::unique_ptr<Progress> make_progress(bool quiet);

}  // namespace beadpack::app
