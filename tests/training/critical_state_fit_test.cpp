// Calibration of the critical-state model recovers known parameters: drained triaxial curves
// from the predictor's driver with thesis Table 6.4's model (f_c = 0.35) at p'_0 = 50, 100 and
// 200 kPa, each dense (e_0 = 0.45) and loose (e_0 = 0.70), to eps_a = 0.25 with 26 points, plus
// Gaussian noise of 0.005 on q / p'_0 and 0.0005 on eps_v (equal in the fit's weighted
// residuals). Fitted back from a start off in every fitted parameter (d held: see the header), for
// 2 noise seeds: all 14 estimates (7 per seed) within 3 standard errors of the truth, at least 11
// within 2 (about 95 % expected, 14 measured; fewer than 11 has probability 0.3 % for 14
// independent estimates, binomial), and the fit's residual at the noise. Bad cases are refused.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <random>

#include "suffusion/training/critical_state_fit.hpp"

namespace suffusion::training {
namespace {

std::vector<TriaxialCase> synthetic_triaxial_cases(const CriticalStateParams& truth, unsigned seed) {
  std::mt19937_64 random(seed);
  std::normal_distribution<double> gauss(0.0, 1.0);
  std::vector<TriaxialCase> cases;
  for (const double p0 : {50e3, 100e3, 200e3}) {
    for (const double e0 : {0.45, 0.70}) {
      TriaxialCase c;
      c.name = "p0 " + std::to_string(static_cast<int>(p0 / 1e3)) + " kPa, e0 " + std::to_string(e0).substr(0, 4);
      c.initial = {e0, 0.35, p0, 0.0};
      for (int k = 0; k <= 25; ++k) c.axial_strain.push_back(0.01 * k);
      const TriaxialPrediction m = predict_triaxial(truth, c);
      for (std::size_t k = 0; k < c.axial_strain.size(); ++k) {
        c.deviatoric_stress_Pa.push_back(m.deviatoric_stress_Pa[k] + 0.005 * p0 * gauss(random));
        c.volumetric_strain.push_back(m.volumetric_strain[k] + 0.0005 * gauss(random));
      }
      cases.push_back(c);
    }
  }
  return cases;
}

TEST(CriticalStateFit, RecoversTheParametersOfSyntheticTriaxialTests) {
  const CriticalStateParams truth = thesis_table_6_4_critical_state();
  CriticalStateParams start = truth;
  start.critical_friction_angle *= 0.8;
  start.coarse_critical_void_ratio *= 1.1;
  start.csl_slope *= 1.5;
  start.shear_modulus_ref_Pa *= 2.0;
  start.bulk_modulus_ref_Pa *= 2.0;
  start.peak_interlocking *= 0.5;
  start.dilatancy_interlocking *= 2.0;
  start.dilatancy_magnitude *= 0.5;
  int within_two = 0;
  for (unsigned seed = 1; seed <= 2; ++seed) {
    const CriticalStateFit fit = fit_critical_state(synthetic_triaxial_cases(truth, seed), start);
    ASSERT_EQ(fit.fitted.size(), 7u) << "seed " << seed;  // phi_c, e_hc_cr0, lambda, G_0, n_p, n_d, A_d
    for (const FittedCriticalStateParameter& f : fit.fitted) {
      const double t = parameter_value(truth, f.parameter);
      const double z = (f.value - t) / f.standard_error;
      std::printf("seed %u %-9s %10.5g +- %-9.3g (true %9.5g, z %+.2f)%s\n", seed, parameter_name(f.parameter), f.value,
                  f.standard_error, t, z, f.at_bound ? " AT BOUND" : "");
      EXPECT_LT(std::fabs(z), 3.0) << parameter_name(f.parameter) << ", seed " << seed;
      within_two += std::fabs(z) < 2.0 ? 1 : 0;
    }
    std::printf("seed %u: rms of q/p'_0 %.5f (noise 0.005), of eps_v %.6f (noise 0.0005)\n", seed, fit.rms_stress_ratio,
                fit.rms_volumetric_strain);
    EXPECT_LT(fit.rms_stress_ratio, 1.1 * 0.005);
    EXPECT_LT(fit.rms_volumetric_strain, 1.1 * 0.0005);
  }
  std::printf("%d of 14 estimates within 2 standard errors of the truth\n", within_two);
  EXPECT_GE(within_two, 11);
}

TEST(CriticalStateFit, RefusesCasesItCannotFit) {
  const CriticalStateParams truth = thesis_table_6_4_critical_state();
  EXPECT_THROW(fit_critical_state({}, truth), std::invalid_argument);
  TriaxialCase short_case{"short", {0.5, 0.35, 50e3, 0.0}, {0.0, 0.01, 0.02}, {0.0, 1e3, 2e3}, {0.0, 1e-4, 2e-4}};
  EXPECT_THROW(fit_critical_state({short_case}, truth), std::invalid_argument);
  TriaxialCase backwards{"backwards", {0.5, 0.35, 50e3, 0.0}, {0.0, 0.02, 0.01, 0.03, 0.04}, {0, 1, 2, 3, 4}, {0, 0, 0, 0, 0}};
  EXPECT_THROW(fit_critical_state({backwards}, truth), std::invalid_argument);
  TriaxialCase no_stress{"no stress", {0.5, 0.35, 0.0, 0.0}, {0.0, 0.01, 0.02, 0.03, 0.04}, {0, 1, 2, 3, 4}, {0, 0, 0, 0, 0}};
  EXPECT_THROW(fit_critical_state({no_stress}, truth), std::invalid_argument);
}

}  // namespace
}  // namespace suffusion::training
