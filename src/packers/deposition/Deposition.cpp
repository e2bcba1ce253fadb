// Copyright (c) 2026 the beadpack authors
// SPDX-License-Identifier: MIT
#include "packers/deposition/Deposition.hpp"

#include "core/Errors.hpp"

namespace beadpack {

// Placeholder until the deposition packer lands (its issue): the command line reports it as not built.
RunResult run_deposition(const Scene&, std::uint64_t, Progress&) {
  throw InputError("method 'deposition' is not built yet in this version of beadpack");
}

}  // namespace beadpack
