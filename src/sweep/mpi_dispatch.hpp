#pragma once
// The sweep across the ranks of an MPI job (`mpirun -np K drumdem sweep PLAN --mpi`): every rank
// runs a pool (pool.hpp) and takes points as it frees up; rank 0 hands out the indices in point
// order, and runs points too between its answers. Nothing but indices travels over MPI: each
// point is a `drumdem run` child, and its results are files in its folder.
#include <cstddef>

#include "src/sweep/pool.hpp"

namespace drumdem::sweep {

struct MpiOutcome {
  int rank = 0, ranks = 1;
  PoolResult local;                              // this rank's own points
  std::size_t ran = 0, skipped = 0, failed = 0;  // summed over the ranks (rank 0 only)
  std::vector<std::string> failures;             // every rank's (rank 0 only)
  int interrupted_by = 0;                        // any rank's signal (rank 0 only)
};

// True if this drumdem was built with MPI (CMake found it).
bool mpi_available();

// MPI_Init, the pools of all ranks, a sum of their counts at rank 0, MPI_Finalize. Needs a
// SignalLatch alive. Throws InputError if the build has no MPI.
MpiOutcome run_mpi(const SweepContext& ctx, int slots_per_rank);

}  // namespace drumdem::sweep
