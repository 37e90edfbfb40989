// Hydraulic conductivity of the eroding mixture, two laws (the scene chooses):
//
//   fines_content:  k = k_0 ([1 - f_c (1 - phi)] / [1 - f_c0 (1 - phi_0)])^(3 m_k)   (thesis Eq 6.16)
//   porosity:       k = k_0 (phi / phi_0)^k_1 ((1 - phi_0) / (1 - phi))^k_2          (thesis Eq 7.10)
//
// Both are written relative to the initial state, so that k = k_0 there. Eqs 6.16 and 7.10 as
// printed use a coefficient k_ref instead, k = k_ref [1 - f_c (1 - phi)]^(3 m_k) and
// k = k_ref phi^k_1 / (1 - phi)^k_2; printed_law_factor() gives the bracket at the initial
// state, so k_0 = k_ref * factor (for Table 6.4's state, factor = 0.044). Scenes may give
// either (docs/erosion-laws.md says which the laboratory scenes use and why).
// 1 - f_c (1 - phi) is the porosity the coarse skeleton would have without its fines.
// k in m/s, the rest [-].
#pragma once

#include "suffusion/predictor/parameter_check.hpp"

namespace suffusion {

enum class PermeabilityLaw { fines_content, porosity };

struct PermeabilityParams {
  PermeabilityLaw law = PermeabilityLaw::fines_content;
  double initial_m_s = 0.0;              // k_0
  double pore_geometry_index = 0.0;      // m_k (fines_content)
  double porosity_exponent = 0.0;        // k_1 (porosity)
  double solid_fraction_exponent = 0.0;  // k_2 (porosity)
};

ParameterCheck check(const PermeabilityParams& params);

double permeability(const PermeabilityParams& params, double porosity, double fines_content,
                    double initial_porosity, double initial_fines_content);

// k and its partial slopes at a state (analytic; fem_ref's Newton Jacobian needs them): d k /
// d phi at fixed f_c and d k / d f_c at fixed phi [m/s].
struct PermeabilitySlopes {
  double permeability_m_s;
  double by_porosity;
  double by_fines_content;
};
PermeabilitySlopes permeability_slopes(const PermeabilityParams& params, double porosity, double fines_content,
                                       double initial_porosity, double initial_fines_content);

// The printed law without its coefficient, at a state: k / k_ref.
double printed_law_factor(const PermeabilityParams& params, double porosity, double fines_content);

}  // namespace suffusion
