// Copyright (c) 2026 the beadpack authors
// SPDX-License-Identifier: MIT
#pragma once

#include <optional>
#include <string>

namespace beadpack {

/// A snapshot of a long run, for whoever watches (a terminal line, a log, nothing).
struct ProgressState {
  std::string phase;   ///< "inserting", "settling", "compressing", ...
  double done = 0.0;   ///< work done in `unit`s (particles in, spheres placed, ...)
  double total = 0.0;  ///< total work in the same unit, 0 when unknown
  std::string unit;    ///< "particles", "spheres", "events"
  std::optional<double> simulated_time;  ///< s, when the method has a clock
  std::optional<double> max_speed;       ///< m/s, when the method has one
  double rate = 0.0;                     ///< work per wall second, e.g. particle-steps/s
  std::string rate_unit;
  std::optional<double> eta_s;  ///< estimated wall seconds left, when the method can tell
};

/// Observer of a run's progress. Packers call `update` at most a few times per second of
/// wall time (never per step in a hot loop), so a virtual call is free here.
class Progress {
 public:
  virtual ~Progress() = default;
  virtual void update(const ProgressState& state) = 0;
  /// Called once when the run ends, to clear a terminal line.
  virtual void finish() {}
};

/// Progress that goes nowhere (tests, --quiet).
class SilentProgress final : public Progress {
 public:
  void update(const ProgressState&) override {}
};

}  // namespace beadpack
