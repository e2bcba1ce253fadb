// Copyright (c) 2026 the beadpack authors
// SPDX-License-Identifier: MIT
#pragma once

#include <functional>

namespace beadpack::app {

/// Runs `command` and returns its exit code; an exception it throws is printed as the
/// command line prints every error ("beadpack: error: ..." for bad input) and becomes the
/// exit code: 2 for InputError, 1 for a failed run, a failed write or anything else. main
/// uses it, and so does rank 0 of an MPI run, which must reach the ranks' last collective
/// call whatever happens (app/Mpi.hpp).
int exit_code_of(const std::function<int()>& command);

}  // namespace beadpack::app
