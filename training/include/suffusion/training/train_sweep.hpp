// The `train sweep` step: the reference runs of a sweep file (sweep_file.hpp), each a
// `suffusion dem` process (sweep_cases.hpp). On one machine, a pool of N processes, one core
// each; under `mpirun -np N` (a build with MPI, SUFFUSION_WITH_MPI), one case at a time per rank.
// A complete run file is kept; an incomplete one resumes from its checkpoint (or restarts when
// it has none). The pool rewrites the catalogue as each case ends; progress: cases done,
// running, failed, and the ETA.
#pragma once

#include <cstdint>
#include <iosfwd>
#include <vector>

#include "suffusion/training/sweep_file.hpp"
#include "suffusion/training/sweep_cases.hpp"

namespace suffusion::training {

struct SweepOutcome {
  std::vector<SweepCase> cases;  // as this process knows them (under MPI, rank 0 knows all)
  bool complete = false;         // every case of the sweep complete
  bool speaks_for_sweep = true;  // the pool, or rank 0 of the MPI ranks
};

// Runs the sweep, `processes` at a time (0: the file's) or, when an MPI launcher started this
// process, on its ranks; progress on `progress`. Throws BadInput for `processes` under mpirun,
// for mpirun when built without MPI, and when the sweep's pattern names no scene.
SweepOutcome run_sweep(const SweepFile& sweep, std::int64_t processes, std::ostream& progress);

}  // namespace suffusion::training
