#include "suffusion/predictor/erosion_uzuoka.hpp"

namespace suffusion {

ParameterCheck check(const UzuokaErosionParams& p) {
  if (auto e = require_positive("uzuoka_erosion.rate_coefficient_per_m", p.rate_coefficient_per_m)) {
    return e;
  }
  return require_fraction_below_one("uzuoka_erosion.final_fines_content", p.final_fines_content);
}

double volume_exchange_rate(const UzuokaErosionParams& p, const UzuokaInputs& in) {
  return p.rate_coefficient_per_m * (1.0 - in.porosity) * (in.fines_content - p.final_fines_content) *
         in.flux_m_s;
}

UzuokaRateDerivatives volume_exchange_rate_derivatives(const UzuokaErosionParams& p,
                                                       const UzuokaInputs& in) {
  const double solid = 1.0 - in.porosity;
  const double erodible = in.fines_content - p.final_fines_content;
  UzuokaRateDerivatives d;
  d.porosity = -p.rate_coefficient_per_m * erodible * in.flux_m_s;
  d.fines_content = p.rate_coefficient_per_m * solid * in.flux_m_s;
  d.flux = p.rate_coefficient_per_m * solid * erodible;
  d.parameters.rate_coefficient_per_m = solid * erodible * in.flux_m_s;
  d.parameters.final_fines_content = -p.rate_coefficient_per_m * solid * in.flux_m_s;
  return d;
}

double uzuoka_rate_coefficient(double volume_exchange_rate, double final_fines_content,
                               const UzuokaInputs& in) {
  return volume_exchange_rate /
         ((1.0 - in.porosity) * (in.fines_content - final_fines_content) * in.flux_m_s);
}

}  // namespace suffusion
