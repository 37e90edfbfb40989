// The `train fit --model critical-state` step: the critical-state model fitted to dem_ref drained
// triaxial runs (critical_state_fit.hpp). The file written holds the fitted [critical_state]
// with the erosion law of the base set, so an erosion fit and a critical-state fit make one set.
// `curves_dir` receives each run's q/p'0 and eps_v against eps_a beside the fitted model's (PNG
// per confining stress, CSV).
#pragma once

#include <iosfwd>
#include <string>
#include <vector>

#include "suffusion/element_files/element_params_file.hpp"

namespace suffusion::training {

struct CriticalStateFitOptions {
  std::vector<std::string> runs;  // sweep catalogues (.csv) or run files (.h5)
  std::string out;                // the parameter file (.toml)
  ElementParamsFile base;         // whose erosion law the written set keeps
  std::string curves_dir;         // empty: no curves
  std::vector<std::string> hold_out;
  unsigned seed = 1;
  bool accept_bounds = false;
  bool cross_validation = true;  // leave each fitted run out
};

// Fits, prints the results to `report` and the leave-one-run-out progress to `progress`, and
// writes options.out. Returns why nothing was written (params_text.hpp's why_not_written), or
// nullptr once the file is written. Throws BadInput for runs it cannot fit.
const char* fit_critical_state_to_runs(const CriticalStateFitOptions& options, std::ostream& report,
                                       std::ostream& progress);

}  // namespace suffusion::training
