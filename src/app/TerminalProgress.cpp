// Copyright (c) 2026 the beadpack authors
// SPDX-License-Identifier: MIT
#include "app/TerminalProgress.hpp"

#include <unistd.h>

#include <cstdio>
#include <string>

namespace beadpack::app {

namespace {
std::string short_number(double v) {
  char buffer[32];
  if (v >= 1e6) {
    std::snprintf(buffer, sizeof buffer, "%.2fM", v / 1e6);
  } else if (v >= 1e4) {
    std::snprintf(buffer, sizeof buffer, "%.1fk", v / 1e3);
  } else {
    std::snprintf(buffer, sizeof buffer, "%.0f", v);
  }
  return buffer;
}

std::string duration(double s) {
  char buffer[32];
  if (s >= 3600) {
    std::snprintf(buffer, sizeof buffer, "%dh%02dm", static_cast<int>(s / 3600),
                  static_cast<int>(s / 60) % 60);
  } else if (s >= 60) {
    std::snprintf(buffer, sizeof buffer, "%dm%02ds", static_cast<int>(s / 60),
                  static_cast<int>(s) % 60);
  } else {
    std::snprintf(buffer, sizeof buffer, "%.0fs", s);
  }
  return buffer;
}
}  // namespace

void TerminalProgress::update(const ProgressState& s) {
  const auto now = std::chrono::steady_clock::now();
  if (m_drawn && now - m_last < std::chrono::milliseconds(200)) return;
  m_last = now;
  std::string line = s.phase;
  if (s.total > 0) {
    line += " " + short_number(s.done) + "/" + short_number(s.total) + " " + s.unit;
  } else if (s.done > 0) {
    line += " " + short_number(s.done) + " " + s.unit;
  }
  char buffer[64];
  if (s.simulated_time) {
    std::snprintf(buffer, sizeof buffer, "  t=%.3fs", *s.simulated_time);
    line += buffer;
  }
  if (s.max_speed) {
    std::snprintf(buffer, sizeof buffer, "  vmax=%.2e m/s", *s.max_speed);
    line += buffer;
  }
  if (s.rate > 0) line += "  " + short_number(s.rate) + " " + s.rate_unit;
  // An estimate can come out negative or NaN (a settling window already run out, no
  // simulated time yet): it says nothing then.
  if (s.eta_s && *s.eta_s >= 0) line += "  ETA " + duration(*s.eta_s);
  std::fprintf(stderr, "\r\033[K%s", line.c_str());
  std::fflush(stderr);
  m_drawn = true;
}

void TerminalProgress::finish() {
  if (m_drawn) std::fprintf(stderr, "\r\033[K");
  m_drawn = false;
}

std::unique_ptr<Progress> make_progress(bool quiet) {
  if (!quiet && ::isatty(STDERR_FILENO)) return std::make_unique<TerminalProgress>();
  return std::make_unique<SilentProgress>();
}

}  // namespace beadpack::app
