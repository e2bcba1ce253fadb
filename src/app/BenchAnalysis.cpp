// Copyright (c) 2026 the beadpack authors
// SPDX-License-Identifier: MIT
#include "app/Bench.hpp"
#include "core/Errors.hpp"

namespace beadpack::app {

// Placeholder until the analysis benchmark lands with its issue.
int bench_analysis(const BenchOptions&) { throw InputError("'beadpack bench analysis' is not built yet"); }

}  // namespace beadpack::app
