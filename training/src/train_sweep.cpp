#include "suffusion/training/train_sweep.hpp"

#include <filesystem>

#include "suffusion/common/bad_input.hpp"
#include "sweep_mpi.hpp"

namespace suffusion::training {

SweepOutcome run_sweep(const SweepFile& sweep, std::int64_t processes, std::ostream& progress) {
  std::filesystem::create_directories(sweep.out_dir);
  SweepOutcome outcome;
  outcome.cases = sweep_cases(sweep);
  if (launched_by_mpi()) {
    if (processes > 0) throw BadInput("train sweep: --processes is for the process pool; under mpirun, -np sets the ranks");
#ifdef SUFFUSION_HAVE_MPI
    bool root = false;
    outcome.complete = sweep_on_mpi_ranks(sweep, outcome.cases, root, progress);
    outcome.speaks_for_sweep = root;
#else
    throw BadInput("train sweep: started by mpirun, but this suffusion was built without MPI (SUFFUSION_WITH_MPI, "
                   "libopenmpi-dev); run it without mpirun for the process pool, or rebuild with MPI");
#endif
  } else {
    outcome.complete = run_in_pool(sweep, outcome.cases, processes > 0 ? processes : sweep.processes, progress) == 0;
  }
  return outcome;
}

}  // namespace suffusion::training
