// The residual-fines erosion law: the thesis law (Eq 6.21 = Eq 7.42) with the remaining
// erodible fraction (m_inf - m_e) replaced by (f_c - f_rhs), as the thesis does for its FEM
// (§7.3, below Eq 7.43), so that the rate depends on the local fines content only:
//
//   n_hat = lambda_e v_f^a_e (p'/p_ref)^b_e (f_c - f_rhs) f_c0          > 0 erodes
//
// Symbols and SI units: f_c current fines content [-]; f_rhs residual fines content [-], below
// which no fines erode; the rest as in erosion_thesis.hpp. Under constant conditions f_c falls
// exponentially toward f_rhs and does not cross it; the law itself is linear in f_c (no clip),
// so that Newton Jacobians stay smooth.
#pragma once

#include "suffusion/predictor/parameter_check.hpp"

namespace suffusion {

struct ResidualFinesErosionParams {
  double rate_coefficient = 0.0;        // lambda_e [s^-1 (m/s)^-a_e]
  double velocity_exponent = 0.0;       // a_e [-]
  double stress_exponent = 0.0;         // b_e [-]
  double reference_stress_Pa = 0.0;     // p_ref
  double residual_fines_content = 0.0;  // f_rhs [-]
};

struct ResidualFinesInputs {
  double seepage_velocity_m_s = 0.0;   // v_f >= 0
  double mean_stress_Pa = 0.0;         // p' > 0
  double fines_content = 0.0;          // f_c
  double initial_fines_content = 0.0;  // f_c0
};

struct ResidualFinesRateDerivatives {
  double seepage_velocity = 0.0;  // d n_hat / d v_f   [1/m]
  double mean_stress = 0.0;       // d n_hat / d p'    [1/(Pa s)]
  double fines_content = 0.0;     // d n_hat / d f_c   [1/s]
  ResidualFinesErosionParams parameters;
};

ParameterCheck check(const ResidualFinesErosionParams& params);

double volume_exchange_rate(const ResidualFinesErosionParams& params,
                            const ResidualFinesInputs& inputs);

// At v_f = 0 with a_e < 1 the velocity derivative is infinite, returned as +inf.
ResidualFinesRateDerivatives volume_exchange_rate_derivatives(
    const ResidualFinesErosionParams& params, const ResidualFinesInputs& inputs);

// The law at a held p' with its stress factor computed once (the dam model's cells hold their
// stresses): n_hat = rate_constant(at, v_f) (f_c - f_rhs) f_c0.
struct ResidualFinesAtStress {
  ResidualFinesErosionParams params;
  double stress_factor;  // (p'/p_ref)^b_e
};
ResidualFinesAtStress at_stress(const ResidualFinesErosionParams& params, double mean_stress_Pa);
// lambda_e v_f^a_e (p'/p_ref)^b_e [1/s]
double rate_constant(const ResidualFinesAtStress& at, double seepage_velocity_m_s);

}  // namespace suffusion
