#include "suffusion/predictor/erosion_residual_fines.hpp"

#include <cmath>

#include "power_law.hpp"

namespace suffusion {

ParameterCheck check(const ResidualFinesErosionParams& p) {
  if (auto e = require_non_negative("residual_fines_erosion.rate_coefficient", p.rate_coefficient)) {
    return e;  // 0: no erosion
  }
  if (auto e = require_non_negative("residual_fines_erosion.velocity_exponent", p.velocity_exponent)) {
    return e;
  }
  if (auto e = require_finite("residual_fines_erosion.stress_exponent", p.stress_exponent)) return e;
  if (auto e = require_positive("residual_fines_erosion.reference_stress_Pa", p.reference_stress_Pa)) {
    return e;
  }
  return require_fraction_below_one("residual_fines_erosion.residual_fines_content",
                                    p.residual_fines_content);
}

double volume_exchange_rate(const ResidualFinesErosionParams& p, const ResidualFinesInputs& in) {
  const double velocity = detail::power(in.seepage_velocity_m_s, p.velocity_exponent).value;
  return p.rate_coefficient * velocity *
         std::pow(in.mean_stress_Pa / p.reference_stress_Pa, p.stress_exponent) *
         (in.fines_content - p.residual_fines_content) * in.initial_fines_content;
}

ResidualFinesAtStress at_stress(const ResidualFinesErosionParams& p, double mean_stress_Pa) {
  return {p, std::pow(mean_stress_Pa / p.reference_stress_Pa, p.stress_exponent)};
}

double rate_constant(const ResidualFinesAtStress& at, double v) {
  return at.params.rate_coefficient * detail::power(v, at.params.velocity_exponent).value * at.stress_factor;
}

ResidualFinesRateDerivatives volume_exchange_rate_derivatives(const ResidualFinesErosionParams& p,
                                                              const ResidualFinesInputs& in) {
  const auto [velocity, dvelocity] = detail::power(in.seepage_velocity_m_s, p.velocity_exponent);
  const double stress = std::pow(in.mean_stress_Pa / p.reference_stress_Pa, p.stress_exponent);
  const double erodible = (in.fines_content - p.residual_fines_content) * in.initial_fines_content;
  const double k = p.rate_coefficient * velocity * stress;  // rate constant [1/s]
  const double rate = k * erodible;

  ResidualFinesRateDerivatives d;
  d.seepage_velocity = p.rate_coefficient * dvelocity * stress * erodible;
  d.mean_stress = p.stress_exponent * rate / in.mean_stress_Pa;
  d.fines_content = k * in.initial_fines_content;
  d.parameters.rate_coefficient = velocity * stress * erodible;
  d.parameters.velocity_exponent = rate == 0.0 ? 0.0 : rate * std::log(in.seepage_velocity_m_s);
  d.parameters.stress_exponent = rate * std::log(in.mean_stress_Pa / p.reference_stress_Pa);
  d.parameters.reference_stress_Pa = -p.stress_exponent * rate / p.reference_stress_Pa;
  d.parameters.residual_fines_content = -k * in.initial_fines_content;
  return d;
}

}  // namespace suffusion
