// Copyright (c) 2026 the beadpack authors
// SPDX-License-Identifier: MIT
#include "packers/ls/Ls.hpp"

#include "core/Errors.hpp"

namespace beadpack {

// Placeholder until the ls packer lands (its issue): the command line reports it as not built.
RunResult run_ls(const Scene&, std::uint64_t, Progress&, const Packing*) {
  throw InputError("method 'ls' is not built yet in this version of beadpack");
}

}  // namespace beadpack
