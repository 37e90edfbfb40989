// A sweep spread over MPI ranks (`mpirun -np N suffusion train sweep SWEEP.toml`): rank r runs
// the pending cases r, r + N, r + 2N, ... one at a time, each as its own `suffusion dem` process
// writing its own run file; rank 0 gathers the outcomes and writes the catalogue when every rank
// is done. Progress: each rank reports its cases on the progress stream (the CLI's stderr).
// Resuming works as for the pool (complete run files are kept), whatever the number of ranks.
#pragma once

#include <cstdlib>
#include <iosfwd>
#include <vector>

#include "suffusion/training/sweep_cases.hpp"

namespace suffusion::training {

// Whether an MPI launcher (Open MPI, MPICH, or one speaking PMI/PMIx) started this process.
inline bool launched_by_mpi() {
  for (const char* variable : {"OMPI_COMM_WORLD_SIZE", "PMI_SIZE", "PMIX_RANK", "MPI_LOCALNRANKS"}) {
    if (std::getenv(variable) != nullptr) return true;
  }
  return false;
}

#ifdef SUFFUSION_HAVE_MPI
// Initialises MPI, runs this rank's share of `cases` with progress on `progress`, gathers every
// case's outcome into `cases` on rank 0 (which writes the catalogue; `root` says which rank this
// is) and finalises MPI. Whether every case of the sweep is complete.
bool sweep_on_mpi_ranks(const SweepFile& sweep, std::vector<SweepCase>& cases, bool& root, std::ostream& progress);
#endif

}  // namespace suffusion::training
