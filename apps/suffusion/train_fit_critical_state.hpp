// `suffusion train fit --model critical-state RUN.h5... --out PARAMS.toml [--base P.toml]
// [--hold-out SCENE,...] [--seed N] [--accept-bounds] [--curves DIR] [--no-cross-validation]`: the critical-state model fitted to dem_ref
// drained triaxial runs (training/critical_state_fit.hpp). The file written holds the fitted
// [critical_state] with the erosion law of the base set (a parameter file, or thesis Table 6.4
// built in), so an erosion fit and a critical-state fit make one set. --curves draws each run's
// q/p'0 and eps_v against eps_a beside the fitted model's (PNG per confining stress, CSV).
#pragma once

#include <string>
#include <vector>

namespace suffusion::cli {

struct CriticalStateFitOptions {
  std::vector<std::string> runs;
  std::string out, base, curves_dir;
  std::vector<std::string> hold_out;
  unsigned seed = 1;
  bool accept_bounds = false;
  bool cross_validation = true;  // leave each fitted run out
};

int train_fit_critical_state(const CriticalStateFitOptions& options);

}  // namespace suffusion::cli
