// The erosion law's calibration as a whole (training/erosion_calibration.hpp) on synthetic runs
// of known parameters (tests/support/synthetic_erosion.hpp; noise 0.002):
//  - the error measures against a hand computation, and 0 / 1 for the true law without noise;
//  - the bootstrap's 95 % intervals over scenes hold the true values;
//  - leaving one scene out, the law fitted to the other ten predicts it to about the noise.
// The fits start far from the truth (Table 6.3).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "suffusion/training/erosion_calibration.hpp"
#include "synthetic_erosion.hpp"

namespace suffusion::training {
namespace {

constexpr double noise = 0.002;

TEST(ErosionCalibration, ErrorMeasuresAgainstAHandComputation) {
  const ThesisErosionParams truth = thesis_table_6_3_cfd_dem();
  const std::vector<ErosionCase> exact = testing::synthetic_erosion_cases(truth, 0.0, 1);
  EXPECT_LT(pooled_error(truth, exact).rms, 1e-15);
  EXPECT_NEAR(pooled_error(truth, exact).r_squared, 1.0, 1e-15);
  // One case shifted by a constant d: rms = d; R^2 = 1 - n d^2 / sum (m - mean)^2.
  ErosionCase shifted = exact[3];
  const double d = 0.01;
  double mean = 0.0, spread = 0.0;
  for (double& m : shifted.mass_loss) mean += m;
  mean /= static_cast<double>(shifted.mass_loss.size());
  for (double& m : shifted.mass_loss) {
    spread += (m - mean) * (m - mean);
    m += d;
  }
  const CaseError e = case_error(truth, shifted);
  EXPECT_NEAR(e.rms, d, 1e-12);
  EXPECT_NEAR(e.r_squared, 1.0 - static_cast<double>(shifted.mass_loss.size()) * d * d / spread, 1e-9);
}

TEST(ErosionCalibration, BootstrapIntervalsHoldTheTruth) {
  const ThesisErosionParams truth = thesis_table_6_3_cfd_dem();
  int inside = 0, count = 0;
  for (unsigned seed = 1; seed <= 2; ++seed) {
    const std::vector<ErosionCase> cases = testing::synthetic_erosion_cases(truth, noise, seed);
    const ErosionCalibration full = calibrate_erosion_law(cases, ErosionFitMethod::staged, testing::far_start(truth));
    const Bootstrap b = bootstrap_erosion_law(cases, ErosionFitMethod::staged, full, 200, seed);
    EXPECT_GE(b.resamples, 190);
    for (const BootstrapInterval& i : b.intervals) {
      const double t = parameter_value(truth, i.parameter);
      std::printf("seed %u %-16s [%.5g, %.5g] true %.5g\n", seed, parameter_name(i.parameter), i.lower, i.upper, t);
      inside += t >= i.lower && t <= i.upper ? 1 : 0;
      ++count;
    }
  }
  // 95 % intervals, 9 per seed: about 17 of 18 expected; fewer than 15 has probability 0.2 %
  // (binomial).
  std::printf("%d of %d intervals hold the truth (measured 17)\n", inside, count);
  EXPECT_EQ(count, 18);
  EXPECT_GE(inside, 15);
}

TEST(ErosionCalibration, LeavingOneSceneOutPredictsItToAboutTheNoise) {
  const ThesisErosionParams truth = thesis_table_6_3_cfd_dem();
  const std::vector<ErosionCase> cases = testing::synthetic_erosion_cases(truth, noise, 1);
  const std::vector<HeldOutScene> cross = leave_one_scene_out(cases, ErosionFitMethod::staged, testing::far_start(truth));
  ASSERT_EQ(cross.size(), cases.size());
  // Interior scenes come within 1.1-2.3 x the noise; case 11, at the design's edge (the highest
  // p' and eta), is an extrapolation: 3.8 x measured. The pooled error: 1.7 x.
  double sum_sq = 0.0;
  for (const HeldOutScene& s : cross) {
    std::printf("%-8s rms %.5f R^2 %.4f\n", s.scene.c_str(), s.error.rms, s.error.r_squared);
    EXPECT_LT(s.error.rms, 5.0 * noise) << s.scene;
    sum_sq += s.error.rms * s.error.rms;
  }
  EXPECT_LT(std::sqrt(sum_sq / static_cast<double>(cross.size())), 2.0 * noise);
}

}  // namespace
}  // namespace suffusion::training
