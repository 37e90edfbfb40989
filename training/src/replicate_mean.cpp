#include "suffusion/training/replicate_mean.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

namespace suffusion::training {

ReplicateMean replicate_mean(const std::vector<std::vector<double>>& by_sample) {
  if (by_sample.empty()) throw std::invalid_argument("replicate_mean: no samples");
  const std::size_t starts = by_sample.front().size();
  for (std::size_t s = 0; s < by_sample.size(); ++s) {
    if (by_sample[s].size() != starts || starts == 0) {
      throw std::invalid_argument("replicate_mean: sample " + std::to_string(s) + " has " +
                                  std::to_string(by_sample[s].size()) + " values, sample 0 " + std::to_string(starts) +
                                  " (accepted: the same number >= 1 for every sample)");
    }
    for (const double x : by_sample[s]) {
      if (!std::isfinite(x)) throw std::invalid_argument("replicate_mean: sample " + std::to_string(s) + " holds " + std::to_string(x));
    }
  }
  const double S = static_cast<double>(by_sample.size()), K = static_cast<double>(starts);
  ReplicateMean r;
  r.samples = static_cast<int>(by_sample.size());
  r.starts = static_cast<int>(starts);
  std::vector<double> sample_means;
  for (const std::vector<double>& runs : by_sample) {
    double m = 0.0;
    for (const double x : runs) m += x / K;
    sample_means.push_back(m);
    r.mean += m / S;
  }
  constexpr double none = std::numeric_limits<double>::quiet_NaN();
  double between = none, within = none;  // mean squares
  if (r.samples > 1) {
    double squares = 0.0;
    for (const double m : sample_means) squares += (m - r.mean) * (m - r.mean);
    between = K * squares / (S - 1.0);
  }
  if (r.starts > 1) {
    double squares = 0.0;
    for (std::size_t s = 0; s < by_sample.size(); ++s) {
      for (const double x : by_sample[s]) squares += (x - sample_means[s]) * (x - sample_means[s]);
    }
    within = squares / (S * (K - 1.0));
  }
  r.start_scatter = std::sqrt(within);
  r.sample_scatter = r.starts > 1 ? std::sqrt(std::max(0.0, (between - within) / K)) : std::sqrt(between);
  const double larger = std::isnan(between) ? within : std::isnan(within) ? between : std::max(between, within);
  r.standard_error = std::isnan(larger) ? 0.0 : std::sqrt(larger / (S * K));
  return r;
}

}  // namespace suffusion::training
