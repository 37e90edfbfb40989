// Calibration of the critical-state model (predictor/critical_state.hpp, thesis Eqs 6.31-6.40)
// to strain-controlled drained triaxial runs: the predictor's own triaxial driver
// (predictor/drained_triaxial.hpp) is run from each case's initial state (e_0, f_c, p'_0) and
// compared with the case's q(eps_a) and eps_v(eps_a).
//
// Fitted: phi_c, the CSL (the coarse skeleton's e_hc,cr0 of Eq 6.40, which sets e_c0 at the
// cases' fines content, and lambda of Eq 6.33), the shear modulus G_0 (K_0 held at its ratio to
// G_0 in the start), and the interlocking and dilatancy parameters n_p, n_d, A_d. Held: n, xi,
// the fines terms of Eq 6.40 (a, m, zeta, f_th, R_d, e_hf,cr0), which runs at one fines content
// cannot determine, and the dilatancy rate d of Eq 6.38: 1 - exp(-d eta) is 1 but for
// eta < 3/d (0.17 at Table 6.4's d = 18), which a triaxial test passes within its first tenth
// of a percent of strain; fitted, d runs to its bound with no finite standard error.
//
// Residuals, two per data point: (q_model - q_run) / p'_0 (a stress ratio) and
// 10 (eps_v,model - eps_v,run) (so that 1 % of volumetric strain weighs as 0.1 of stress ratio).
// The model has no parameter derivatives: the Jacobian is by central differences.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "suffusion/predictor/critical_state.hpp"
#include "suffusion/training/least_squares.hpp"

namespace suffusion::training {

struct TriaxialCase {
  std::string name;
  SoilState initial;                  // e_0, f_c, p'_0 at the test's start (q ignored)
  std::vector<double> axial_strain;   // eps_a, increasing
  std::vector<double> deviatoric_stress_Pa;
  std::vector<double> volumetric_strain;  // compaction positive
};

enum class CriticalStateParameter { phi_c, e_hc_cr0, lambda, G_0, n_p, n_d, A_d };
const char* parameter_name(CriticalStateParameter p);  // the key of parameter files' [critical_state]
const char* parameter_unit(CriticalStateParameter p);
double parameter_value(const CriticalStateParams& params, CriticalStateParameter p);  // file units (deg, MPa)

struct FittedCriticalStateParameter {
  CriticalStateParameter parameter;
  double value = 0.0, standard_error = 0.0;  // file units
  double lower = 0.0, upper = 0.0;
  bool at_bound = false;
};

struct CriticalStateFit {
  CriticalStateParams params;
  std::vector<FittedCriticalStateParameter> fitted;
  double rms_stress_ratio = 0.0;        // of (q_model - q_run) / p'_0
  double rms_volumetric_strain = 0.0;   // of eps_v,model - eps_v,run
  bool converged = true;                // the local method met its tolerance
};

// The model's q and eps_v at the case's strains.
struct TriaxialPrediction {
  std::vector<double> deviatoric_stress_Pa, volumetric_strain;
};
TriaxialPrediction predict_triaxial(const CriticalStateParams& params, const TriaxialCase& c);

// Throws std::invalid_argument for no cases, a case with fewer than 5 points or strains that
// do not increase, or an initial state the model refuses.
CriticalStateFit fit_critical_state(const std::vector<TriaxialCase>& cases, const CriticalStateParams& start,
                                    const LeastSquaresSettings& settings = {});

// A case from a `suffusion dem` run file with test.type = "drained_triaxial": the rows of the
// test, the initial state from its first row and the prepared fines content. Throws
// std::invalid_argument naming the file otherwise.
TriaxialCase triaxial_case_from_run(const std::filesystem::path& run_file);

}  // namespace suffusion::training
