// The `train fit` step for the thesis erosion law (Eqs 6.1-6.2): constant-gradient suffusion runs
// of dem_ref, given as sweep catalogues (their complete runs) or run files, fitted
// (erosion_calibration.hpp); each parameter reported with its standard error and bootstrap
// interval, the error of every fitted and held-out run, and the leave-one-scene-out error; a
// parameter file written (kind = "element_params", SI units) that `suffusion predict` reads. A
// fit with a parameter at its bound, or without a finite standard error, is reported and nothing
// is written unless `accept_bounds` says to, and then the file says so.
#pragma once

#include <iosfwd>
#include <string>
#include <vector>

#include "suffusion/common/progress.hpp"
#include "suffusion/training/erosion_calibration.hpp"

namespace suffusion::training {

struct ErosionLawFitOptions {
  std::vector<std::string> inputs;  // sweep catalogues (.csv) or run files (.h5)
  std::string out;                  // the parameter file (.toml)
  std::vector<std::string> hold_out;  // scenes left out of the fit and scored after it
  ErosionFitMethod method = ErosionFitMethod::staged;
  int bootstrap = 200;  // resamples; 0: none
  bool cross_validation = true;
  double peak_stress_ratio = 0.85;  // HK-CDG's DEM peak stress ratio (thesis §6.2.3)
  unsigned seed = 1;
  int starts = 4;  // global searches of the erosion law's box, seeds seed .. seed + starts - 1
  bool accept_bounds = false;
};

const char* method_name(ErosionFitMethod method);  // "staged", "joint"

// Fits, prints the results to `report` and the bootstrap's and folds' progress to `progress`,
// and writes options.out. Returns why nothing was written (params_text.hpp's why_not_written),
// or nullptr once the file is written. Throws BadInput for runs it cannot fit and a --hold-out
// scene that names none of them.
const char* fit_erosion_law_to_runs(const ErosionLawFitOptions& options, std::ostream& report,
                                    std::ostream& progress, ProgressStyle progress_style);

}  // namespace suffusion::training
