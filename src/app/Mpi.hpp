// Copyright (c) 2026 the beadpack authors
// SPDX-License-Identifier: MIT
#pragma once

// The optional MPI layer (CMake's BEADPACK_MPI, AUTO by default): `mpirun -n K beadpack
// sweep ...` gives each rank the slice `--shard rank+1/K` of the runs, and rank 0 writes the
// summaries once every rank is done, as `beadpack merge` would; compare splits its runs the
// same way. Without MPI (or under one rank) every call here
// is the serial answer, so the rest of the command line never tests for it.

namespace beadpack::app {

struct MpiWorld {
  int rank = 0;
  int size = 1;
  int local_size = 1;  ///< ranks on this machine (they share its cores)
};

/// Starts MPI when built with it (call once, first thing in main); a no-op otherwise.
void mpi_start(int& argc, char**& argv);
/// Ends MPI (call once, before main returns).
void mpi_stop();
/// This process's place in the run.
MpiWorld mpi_world();
/// Waits until every rank has reached it (nothing without MPI).
void mpi_barrier();
/// The largest of every rank's `code` (0 without MPI: `code` itself).
int mpi_max(int code);

}  // namespace beadpack::app
