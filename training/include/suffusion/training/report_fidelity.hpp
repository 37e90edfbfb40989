// The `report fidelity` step: does a scene's final mass loss hold when it runs larger? Runs the
// scene at two fidelities (A and B times its coarse grains), N seeds each, and compares the mean
// final mass loss against a tolerance (absolute, mass-loss ratio). A long check, not a test: the
// fidelities at which the mass loss settles take minutes per run (docs/cfd.md).
#pragma once

#include <cstdint>
#include <iosfwd>
#include <string>
#include <vector>

namespace suffusion::training {

struct FidelityOptions {
  std::string scene_file;
  std::vector<std::int64_t> fidelities{2, 4};
  int seeds = 2;
  double tolerance = 0.02;
  std::int64_t processes = 1;
  bool resume = false;  // keep what this build ran before (rve_runs.hpp)
};

// Runs them (the pool's progress and each run's mass loss on `progress`), prints each fidelity's
// mean loss and the change on `out`; whether the change is within the tolerance. Throws BadInput
// when the scene file is missing, std::runtime_error when a run fails.
bool report_fidelity(const FidelityOptions& options, std::ostream& out, std::ostream& progress);

}  // namespace suffusion::training
