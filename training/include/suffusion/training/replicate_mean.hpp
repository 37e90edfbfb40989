// The mean of a measure replicated at two levels, and its standard error: S samples (seeds:
// grain dispersals), each run from K perturbed starts (e.g. the gravity balance ended at K
// settling windows). A run's value is then m + a_s + e_sk, with a_s the sample's part (variance
// sigma_a^2) and e_sk the start's (sigma_e^2). The mean over all S K runs has the variance
// (sigma_a^2 + sigma_e^2 / K) / S. The variance components come from the balanced one-way
// analysis of variance,
//   MS_between = K sum_s (mean_s - mean)^2 / (S - 1),  MS_within = sum_sk (x_sk - mean_s)^2 / (S (K - 1)),
//   sigma_e^2 = MS_within,  sigma_a^2 = max(0, (MS_between - MS_within) / K),
// the sample component truncated at zero (the usual estimator; it never reads a start scatter
// larger than the sample scatter as negative sample variance). So the standard error is
// sqrt(max(MS_between, MS_within) / (S K)); with K = 1 it is the usual one of S values, and a
// few samples that happen to agree cannot make it smaller than the start scatter allows.
#pragma once

#include <vector>

namespace suffusion::training {

struct ReplicateMean {
  double mean = 0.0;
  double standard_error = 0.0;     // 0 with one run
  double start_scatter = 0.0;      // sigma_e: the standard deviation of one run over its starts; NaN for K = 1
  double sample_scatter = 0.0;     // sigma_a (truncated at 0); NaN for S = 1
  int samples = 0, starts = 0;     // S, K
};

// `by_sample[s][k]`: sample s, start k; every sample with the same K >= 1.
// Throws std::invalid_argument for no samples, an empty or unequal sample, or a non-finite value.
ReplicateMean replicate_mean(const std::vector<std::vector<double>>& by_sample);

}  // namespace suffusion::training
