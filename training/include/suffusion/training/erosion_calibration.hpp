// The erosion law's calibration as a whole: the thesis §6.2.3 procedure (Eq 6.2 to the final
// losses, then Eq 6.1 to the time curves) or the joint fit of all nine parameters; the error of
// a parameter set on a case; and the two uncertainty measures of a calibration:
//  - a bootstrap over scenes: scenes (all seeds of one scene together, since they share their
//    conditions) drawn with replacement, each resample refitted by the local method from the
//    full fit's optimum; the 2.5 and 97.5 percentiles of each parameter;
//  - leave one scene out: the whole procedure (global search included) on the other scenes,
//    scored on the scene left out.
#pragma once

#include <cstddef>
#include <functional>
#include <string>
#include <vector>

#include "suffusion/training/erosion_fit.hpp"

namespace suffusion::training {

enum class ErosionFitMethod { staged, joint };

struct ErosionCalibration {
  ThesisErosionParams params;
  std::vector<FittedParameter> fitted;  // Eq 6.2's then Eq 6.1's parameters
  double rms_residual = 0.0;            // of the mass-loss curves fitted
  bool converged = true;                // every stage's local method met its tolerance
};

ErosionCalibration calibrate_erosion_law(const std::vector<ErosionCase>& cases, ErosionFitMethod method,
                                         const ThesisErosionParams& start, const LeastSquaresSettings& settings = {});

// The law's error on one case's mass-loss curve: rms (fraction of the fines) and the coefficient
// of determination R^2 = 1 - SS_res / SS_tot about the case's mean loss.
struct CaseError {
  double rms = 0.0;
  double r_squared = 0.0;
};
CaseError case_error(const ThesisErosionParams& params, const ErosionCase& c);
// Over the points of several cases together.
CaseError pooled_error(const ThesisErosionParams& params, const std::vector<ErosionCase>& cases);

struct BootstrapInterval {
  ErosionParameter parameter;
  double lower = 0.0, upper = 0.0;  // 2.5 and 97.5 percentiles, parameter units
};
struct Bootstrap {
  std::vector<BootstrapInterval> intervals;  // in the order of the calibration's parameters
  int resamples = 0;                         // refitted
  int failed = 0;                            // resamples the fit refused (too few distinct data)
  std::string first_failure;                 // the first refusal's reason; empty if none
};
// Told after each refit (resample or fold) how many of how many are done.
using CalibrationProgress = std::function<void(std::size_t done, std::size_t total)>;

// Throws std::invalid_argument for fewer than 2 scenes or resamples < 20.
Bootstrap bootstrap_erosion_law(const std::vector<ErosionCase>& cases, ErosionFitMethod method,
                                const ErosionCalibration& full, int resamples, unsigned seed,
                                const LeastSquaresSettings& settings = {}, const CalibrationProgress& progress = {});

struct HeldOutScene {
  std::string scene;
  CaseError error;  // pooled over the scene's seeds
};
// Throws std::invalid_argument for fewer than 3 scenes.
std::vector<HeldOutScene> leave_one_scene_out(const std::vector<ErosionCase>& cases, ErosionFitMethod method,
                                              const ThesisErosionParams& start, const LeastSquaresSettings& settings = {},
                                              const CalibrationProgress& progress = {});

}  // namespace suffusion::training
