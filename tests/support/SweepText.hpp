// Copyright (c) 2026 the beadpack authors
// SPDX-License-Identifier: MIT
#pragma once

// Sweep files written in a test: the quick scene (seconds a run), two seeds and two metrics
// with no timing in them, so that two sweeps' sweep.csv compare byte for byte.

#include <string>

namespace beadpack::test {

/// A sweep of experiments/scenes/quick.toml: `methods` a TOML array's inside (e.g.
/// "\"deposition\", \"ls\""), two seeds, packing_fraction.sensor and coordination.all.mean,
/// and one [[parameter]] of `key` with `values` (a TOML array's inside).
inline std::string quick_sweep_text(const std::string& methods, const std::string& key,
                                    const std::string& values) {
  return "scene = \"" + std::string(BEADPACK_SOURCE_DIR) +
         "/experiments/scenes/quick.toml\"\n"
         "methods = [" +
         methods +
         "]\nseeds = 2\n"
         "metrics = [\"packing_fraction.sensor\", \"coordination.all.mean\"]\n"
         "[[parameter]]\nkey = \"" +
         key + "\"\nvalues = [" + values + "]\n";
}

}  // namespace beadpack::test
