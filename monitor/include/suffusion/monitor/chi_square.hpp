// The central band of the chi-square distribution, for the consistency test of a Kalman filter's
// innovations: the normalised innovation squared (NIS) of a reading with k observations follows
// chi-square(k) while the filter's model and noise fit the readings (Bar-Shalom, Li and
// Kirubarajan 2001, "Estimation with Applications to Tracking and Navigation", §5.4).
//
//   lower = F^-1((1 - p) / 2; k),  upper = F^-1((1 + p) / 2; k)
//
// F is the chi-square distribution function with k degrees of freedom, p the probability inside
// the band. A NIS below the band means the filter overstates its uncertainty, above it that it
// understates it (or that the soil does something the model does not).
#pragma once

namespace suffusion::monitor {

struct ChiSquareBand {
  double lower;
  double upper;
};

// The band by GSL's quantiles (gsl_cdf_chisq_Pinv / _Qinv) for k = dof <= chi_square_exact_max_dof;
// above, the Wilson-Hilferty cube-root approximation (Wilson and Hilferty 1931, PNAS 17:684),
// whose relative error at p = 0.99 is below 8e-4 from k = 64 and falls as k grows, and
// which cannot fail to converge (GSL's inverse aborts for some large k). Throws
// std::invalid_argument for dof < 1 or p outside (0, 1).
ChiSquareBand chi_square_band(int dof, double probability);

inline constexpr int chi_square_exact_max_dof = 64;

}  // namespace suffusion::monitor
