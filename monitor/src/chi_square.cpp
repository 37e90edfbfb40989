#include "suffusion/monitor/chi_square.hpp"

#include <gsl/gsl_cdf.h>

#include <cmath>
#include <stdexcept>
#include <string>

#include "number_text.hpp"

namespace suffusion::monitor {

ChiSquareBand chi_square_band(int dof, double probability) {
  if (dof < 1)
    throw std::invalid_argument("chi-square band: dof is " + std::to_string(dof) +
                                "; accepted: 1 or more");
  if (!(probability > 0.0 && probability < 1.0)) {
    throw std::invalid_argument("chi-square band: probability is " + number_text(probability) +
                                "; accepted: 0 < probability < 1");
  }
  const double tail = 0.5 * (1.0 - probability);  // outside the band on each side
  const double k = dof;
  if (dof <= chi_square_exact_max_dof) {
    // The upper quantile from Q = 1 - P keeps its digits when the tail is small.
    return {gsl_cdf_chisq_Pinv(tail, k), gsl_cdf_chisq_Qinv(tail, k)};
  }
  // (X/k)^(1/3) is near normal with mean 1 - 2/(9k) and variance 2/(9k).
  const double z = gsl_cdf_ugaussian_Qinv(tail);
  const double variance = 2.0 / (9.0 * k);
  const auto quantile = [&](double z_side) {
    return k * std::pow(1.0 - variance + z_side * std::sqrt(variance), 3);
  };
  return {quantile(-z), quantile(z)};
}

}  // namespace suffusion::monitor
