// Copyright (c) 2026 the beadpack authors
// SPDX-License-Identifier: MIT
#include "app/Mpi.hpp"

#if BEADPACK_MPI
#include <mpi.h>

#include <cstdlib>
#endif

namespace beadpack::app {

#if BEADPACK_MPI

namespace {
bool started = false;
MpiWorld world;  // read once in mpi_start: the split below is collective

// What the common launchers put in each rank's environment: OpenMPI's mpirun, MPICH's Hydra,
// and PMI/PMIx (Slurm's srun --mpi=pmi2|pmix). Without any of them the process is a serial
// run: MPI_Init would make it a singleton, which costs OpenMPI 4 about 0.7 s per command
// (measured on `beadpack --version`) and gives the answer a serial run has anyway.
bool started_by_launcher() {
  for (const char* name : {"OMPI_COMM_WORLD_SIZE", "PMI_SIZE", "PMIX_RANK", "MPI_LOCALNRANKS"})
    if (std::getenv(name) != nullptr) return true;
  return false;
}

}  // namespace

void mpi_start(int& argc, char**& argv) {
  if (!started_by_launcher()) return;
  int provided = 0;
  // Runs use OpenMP and std::thread inside a rank; only the main thread calls MPI.
  MPI_Init_thread(&argc, &argv, MPI_THREAD_FUNNELED, &provided);
  started = true;
  MPI_Comm_rank(MPI_COMM_WORLD, &world.rank);
  MPI_Comm_size(MPI_COMM_WORLD, &world.size);
  MPI_Comm local;
  MPI_Comm_split_type(MPI_COMM_WORLD, MPI_COMM_TYPE_SHARED, world.rank, MPI_INFO_NULL, &local);
  MPI_Comm_size(local, &world.local_size);
  MPI_Comm_free(&local);
}

void mpi_stop() {
  if (started) MPI_Finalize();
  started = false;
}

MpiWorld mpi_world() { return started ? world : MpiWorld{}; }

void mpi_barrier() {
  if (started) MPI_Barrier(MPI_COMM_WORLD);
}

int mpi_max(int code) {
  if (!started) return code;
  int worst = code;
  MPI_Allreduce(&code, &worst, 1, MPI_INT, MPI_MAX, MPI_COMM_WORLD);
  return worst;
}

#else

void mpi_start(int&, char**&) {}
void mpi_stop() {}
MpiWorld mpi_world() { return {}; }
void mpi_barrier() {}
int mpi_max(int code) { return code; }

#endif

}  // namespace beadpack::app
