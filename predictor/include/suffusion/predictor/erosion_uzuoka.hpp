// The Uzuoka-Borja erosion law (thesis Eq 4.5, after Uzuoka & Borja 2012), for comparison:
//
//   n_hat = lambda_e (1 - phi) (f_c - f_c_inf) |q_w|                     > 0 erodes
//
// The thesis prints it with a minus sign (n_hat < 0 for erosion); here n_hat > 0 erodes, as
// everywhere in this product (conventions.hpp), so lambda_e > 0. Symbols and SI units:
// lambda_e [1/m]; phi porosity [-]; f_c fines content [-]; f_c_inf final fines content [-];
// |q_w| magnitude of the Darcy flux [m/s]; n_hat [1/s]. Eq 4.6 inverts it for lambda_e.
#pragma once

#include "suffusion/predictor/parameter_check.hpp"

namespace suffusion {

struct UzuokaErosionParams {
  double rate_coefficient_per_m = 0.0;  // lambda_e
  double final_fines_content = 0.0;     // f_c_inf [-]
};

struct UzuokaInputs {
  double porosity = 0.0;       // phi in (0, 1)
  double fines_content = 0.0;  // f_c
  double flux_m_s = 0.0;       // |q_w| >= 0
};

struct UzuokaRateDerivatives {
  double porosity = 0.0;       // d n_hat / d phi    [1/s]
  double fines_content = 0.0;  // d n_hat / d f_c    [1/s]
  double flux = 0.0;           // d n_hat / d |q_w|  [1/m]
  UzuokaErosionParams parameters;
};

ParameterCheck check(const UzuokaErosionParams& params);

double volume_exchange_rate(const UzuokaErosionParams& params, const UzuokaInputs& inputs);

UzuokaRateDerivatives volume_exchange_rate_derivatives(const UzuokaErosionParams& params,
                                                       const UzuokaInputs& inputs);

// Eq 4.6: lambda_e [1/m] from a measured exchange rate (the inverse analysis of CFD-DEM runs).
double uzuoka_rate_coefficient(double volume_exchange_rate, double final_fines_content,
                               const UzuokaInputs& inputs);

}  // namespace suffusion
