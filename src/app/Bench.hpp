// Copyright (c) 2026 the beadpack authors
// SPDX-License-Identifier: MIT
#pragma once

#include <string>
#include <vector>

namespace beadpack::app {

/// Options shared by every benchmark (`beadpack bench WHAT ...`).
struct BenchOptions {
  bool quick = false;  ///< smaller sizes, for a smoke run in CI
  bool quiet = false;
  int threads = 1;                  ///< OpenMP threads (1: the single-core figures the issues ask)
  std::string out;                  ///< also write the figures as JSON here (empty: no file)
  std::vector<std::string> scenes;  ///< scene files to bench instead of the defaults
};

/// Each prints a table of figures on stdout and returns the exit code. One file each.
int bench_dem(const BenchOptions& options);
int bench_deposition(const BenchOptions& options);
int bench_ls(const BenchOptions& options);
int bench_analysis(const BenchOptions& options);

}  // namespace beadpack::app
