// Copyright (c) 2026 the beadpack authors
// SPDX-License-Identifier: MIT
#include "packers/dem/Dem.hpp"

#include "core/Errors.hpp"

namespace beadpack {

// Placeholder until the dem packer lands (its issue): the command line reports it as not built.
RunResult run_dem(const Scene&, std::uint64_t, Progress&) {
  throw InputError("method 'dem' is not built yet in this version of beadpack");
}

}  // namespace beadpack
