#include "suffusion/predictor/permeability.hpp"

#include <cmath>

#include "power_law.hpp"

namespace suffusion {

ParameterCheck check(const PermeabilityParams& p) {
  if (auto e = require_positive("permeability.initial_m_s", p.initial_m_s)) return e;
  if (auto e = require_non_negative("permeability.pore_geometry_index", p.pore_geometry_index)) return e;
  if (auto e = require_non_negative("permeability.porosity_exponent", p.porosity_exponent)) return e;
  return require_non_negative("permeability.solid_fraction_exponent", p.solid_fraction_exponent);
}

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

}  // namespace suffusion
