// Calibration of the thesis erosion law (predictor/erosion_thesis.hpp) to suffusion runs, as
// thesis §6.2.3 does it: Eq 6.2 (m0, L1, L2, c_e, s, v_fc) to the final mass losses, then
// Eq 6.1 (lambda_e, a_e, b_e) to the time curves with Eq 6.2 held; or all nine jointly to the
// time curves. p_ref and M_p are held. The model is evaluated by predictor's own functions
// and its analytic parameter derivatives (no second copy of the law).
//
// Variables: the scale parameters (m0, c_e, s, lambda_e) are fitted by their logarithm (they
// span decades and must stay positive), the others as they are; standard errors are given for
// the parameters themselves (delta method, s.e.(theta) = theta s.e.(log theta)).
#pragma once

#include <string>
#include <vector>

#include "suffusion/predictor/erosion_thesis.hpp"
#include "suffusion/training/least_squares.hpp"

namespace suffusion::training {

// One suffusion run at constant conditions: its mass-loss curve (time from the start of the
// erosion); the last point is the final loss.
struct ErosionCase {
  std::string name;
  ErosionConditions conditions;
  std::vector<double> time_s;
  std::vector<double> mass_loss;  // fraction of the initial fines
};

enum class ErosionParameter { m0, L1, L2, c_e, s, v_fc, lambda_e, a_e, b_e };
double parameter_value(const ThesisErosionParams& params, ErosionParameter p);  // in SI
const char* parameter_name(ErosionParameter p);  // the key of parameter files' [erosion] table
const char* parameter_unit(ErosionParameter p);

struct FittedParameter {
  ErosionParameter parameter;
  double value = 0.0;
  double standard_error = 0.0;
  double lower = 0.0, upper = 0.0;  // the search bounds, in the parameter's units
  bool at_bound = false;
};

struct ErosionFit {
  ThesisErosionParams params;        // the start with the fitted values in place
  std::vector<FittedParameter> fitted;
  double rms_residual = 0.0;         // of the data fitted (mass-loss fraction)
  std::size_t residuals = 0;
  int evaluations = 0;
  bool converged = true;             // the local method met its tolerance
};

enum class ErosionFitTarget { final_losses, time_curves, joint };

// Fits the target's parameters from `start` (which holds the others, and p_ref). Throws
// std::invalid_argument for no cases, a case without points, times or losses that are not
// finite, or fewer data than parameters.
ErosionFit fit_erosion_law(const std::vector<ErosionCase>& cases, ErosionFitTarget target,
                           const ThesisErosionParams& start, const LeastSquaresSettings& settings = {});

// The law's mass loss of `c` at its times (Eq 6.1 under its constant conditions).
std::vector<double> predicted_mass_loss(const ThesisErosionParams& params, const ErosionCase& c);

}  // namespace suffusion::training
