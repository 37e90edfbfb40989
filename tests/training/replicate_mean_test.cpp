// replicate_mean: the mean of runs over samples and perturbed starts, and its standard error
// (training/include/suffusion/training/replicate_mean.hpp), against hand computations and a
// Monte Carlo of the random-effects model it assumes.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>
#include <stdexcept>

#include "suffusion/training/replicate_mean.hpp"

namespace {

using suffusion::training::replicate_mean;
using suffusion::training::ReplicateMean;

TEST(ReplicateMean, SamplesThatDifferMoreThanTheirStartsSetTheError) {
  // Sample means 2, 4, 6 (mean 4): MS_between = 2 (4 + 0 + 4) / 2 = 8; MS_within = (1 + 1 + 4 + 4 + 4 + 4) / 3 = 6.
  const ReplicateMean r = replicate_mean({{1.0, 3.0}, {2.0, 6.0}, {4.0, 8.0}});
  EXPECT_DOUBLE_EQ(r.mean, 4.0);
  EXPECT_DOUBLE_EQ(r.standard_error, std::sqrt(8.0 / 6.0));
  EXPECT_DOUBLE_EQ(r.start_scatter, std::sqrt(6.0));
  EXPECT_DOUBLE_EQ(r.sample_scatter, 1.0);  // sqrt((8 - 6) / 2)
  EXPECT_EQ(r.samples, 3);
  EXPECT_EQ(r.starts, 2);
}

TEST(ReplicateMean, SamplesThatAgreeByChanceCannotHideTheStartScatter) {
  // Every sample's mean is 2: MS_between = 0, MS_within = (4 + 4 + 1 + 1 + 0 + 0) / 3 = 10 / 3.
  const ReplicateMean r = replicate_mean({{0.0, 4.0}, {1.0, 3.0}, {2.0, 2.0}});
  EXPECT_DOUBLE_EQ(r.mean, 2.0);
  EXPECT_DOUBLE_EQ(r.standard_error, std::sqrt(10.0 / 3.0 / 6.0));
  EXPECT_DOUBLE_EQ(r.sample_scatter, 0.0);
}

TEST(ReplicateMean, OneStartEachIsTheStandardErrorOfTheSampleValues) {
  const std::vector<double> x{2.48, 6.37, 4.72, 3.10};
  double mean = 0.0;
  for (const double v : x) mean += v / 4.0;
  double squares = 0.0;
  for (const double v : x) squares += (v - mean) * (v - mean);
  const ReplicateMean r = replicate_mean({{x[0]}, {x[1]}, {x[2]}, {x[3]}});
  EXPECT_NEAR(r.mean, mean, 1e-15);
  EXPECT_NEAR(r.standard_error, std::sqrt(squares / 3.0 / 4.0), 1e-15);
  EXPECT_TRUE(std::isnan(r.start_scatter));
  EXPECT_EQ(replicate_mean({{5.0}}).standard_error, 0.0);
}

// Over many draws of x_sk = a_s + e_sk (a ~ N(0, sigma_a^2), e ~ N(0, sigma_e^2)), the estimated
// variance of the mean is unbiased or above: max(MS_b, MS_w) >= MS_b, whose expectation is S K
// times the true variance; and at most that plus E[MS_w] = sigma_e^2, so
//   1 <= E[se^2] / var <= 1 + sigma_e^2 / (K sigma_a^2 + sigma_e^2).
// The Monte Carlo mean of 40,000 draws has a relative error of about 1 % (sd of a chi-square
// ratio with 2-6 degrees of freedom over sqrt(40,000)); the bounds are checked with 3 % slack.
TEST(ReplicateMean, ItsVarianceEstimateIsNeverBiasedLowAndBoundedAbove) {
  std::mt19937_64 random(20261221);
  for (const double sigma_a : {0.0, 0.5, 2.0}) {
    const double sigma_e = 1.0;
    constexpr int S = 3, K = 3, draws = 40000;
    std::normal_distribution<double> sample_part(0.0, sigma_a > 0.0 ? sigma_a : 1.0), start_part(0.0, sigma_e);
    double sum = 0.0;
    int within_one_error = 0;
    for (int d = 0; d < draws; ++d) {
      std::vector<std::vector<double>> x(S, std::vector<double>(K));
      for (auto& sample : x) {
        const double a = sigma_a > 0.0 ? sample_part(random) : 0.0;
        for (double& v : sample) v = a + start_part(random);
      }
      const ReplicateMean r = replicate_mean(x);
      sum += r.standard_error * r.standard_error;
      within_one_error += std::abs(r.mean) <= r.standard_error;
    }
    const double truth = (sigma_a * sigma_a + sigma_e * sigma_e / K) / S;
    const double ratio = sum / draws / truth;
    const double upper = 1.0 + sigma_e * sigma_e / (K * sigma_a * sigma_a + sigma_e * sigma_e);
    EXPECT_GT(ratio, 1.0 - 0.03) << "sigma_a " << sigma_a;
    EXPECT_LT(ratio, upper + 0.03) << "sigma_a " << sigma_a;
    // A null difference stays within one standard error in 68 % of the draws for a known error;
    // with S = 3 and the samples dominating, the error has 2 degrees of freedom, and Student's
    // t_2 has P(|t| <= 1) = 1 / sqrt(3) = 57.7 %: the estimate must do at least that well.
    EXPECT_GT(within_one_error, 0.567 * draws) << "sigma_a " << sigma_a << ": ratio " << ratio;
    std::printf("sigma_a %.1f: E[se^2] / var = %.3f (bounds 1 and %.3f), |mean| <= se in %.1f %% of draws\n", sigma_a,
                ratio, upper, 100.0 * within_one_error / draws);
  }
}

TEST(ReplicateMean, RefusesWhatItCannotAverage) {
  EXPECT_THROW(replicate_mean({}), std::invalid_argument);
  EXPECT_THROW(replicate_mean({{1.0, 2.0}, {3.0}}), std::invalid_argument);
  EXPECT_THROW(replicate_mean({{}}), std::invalid_argument);
  EXPECT_THROW(replicate_mean({{1.0, std::numeric_limits<double>::quiet_NaN()}}), std::invalid_argument);
}

}  // namespace
