#include "suffusion/predictor/permeability.hpp"

#include <cmath>

#include "suffusion/predictor/parameter_tables.hpp"
#include "power_law.hpp"

namespace suffusion {

ParameterCheck check(const PermeabilityParams& p) { return check_against(permeability_parameters, p); }

double printed_law_factor(const PermeabilityParams& p, double phi, double f_c) {
  if (p.law == PermeabilityLaw::fines_content) {
    return std::pow(1.0 - f_c * (1.0 - phi), 3.0 * p.pore_geometry_index);
  }
  return std::pow(phi, p.porosity_exponent) / std::pow(1.0 - phi, p.solid_fraction_exponent);
}

// initial_m_s * printed_law_factor(now) / printed_law_factor(initial), with one power per factor
// (the rates evaluate it at every step).
double permeability(const PermeabilityParams& p, double phi, double f_c, double phi0, double f_c0) {
  if (p.law == PermeabilityLaw::fines_content) {
    const double skeleton = 1.0 - f_c * (1.0 - phi);
    const double skeleton0 = 1.0 - f_c0 * (1.0 - phi0);
    return p.initial_m_s * detail::integer_aware_pow(skeleton / skeleton0, 3.0 * p.pore_geometry_index);
  }
  return p.initial_m_s * detail::integer_aware_pow(phi / phi0, p.porosity_exponent) *
         detail::integer_aware_pow((1.0 - phi0) / (1.0 - phi), p.solid_fraction_exponent);
}

// fines_content: k = k_0 (s / s_0)^(3 m_k) with s = 1 - f_c (1 - phi), so d k / d s = 3 m_k k / s,
// d s / d phi = f_c, d s / d f_c = -(1 - phi). porosity: d ln k / d phi = k_1 / phi + k_2 / (1 - phi).
PermeabilitySlopes permeability_slopes(const PermeabilityParams& p, double phi, double f_c, double phi0,
                                       double f_c0) {
  const double k = permeability(p, phi, f_c, phi0, f_c0);
  if (p.law == PermeabilityLaw::fines_content) {
    const double by_skeleton = 3.0 * p.pore_geometry_index * k / (1.0 - f_c * (1.0 - phi));
    return {k, by_skeleton * f_c, -by_skeleton * (1.0 - phi)};
  }
  return {k, k * (p.porosity_exponent / phi + p.solid_fraction_exponent / (1.0 - phi)), 0.0};
}

}  // namespace suffusion
