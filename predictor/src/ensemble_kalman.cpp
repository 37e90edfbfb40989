#include "suffusion/predictor/ensemble_kalman.hpp"

#include <Eigen/Cholesky>
#include <algorithm>
#include <cmath>

namespace suffusion {

double NormalDeviates::uniform() {
  state_ += 0x9E3779B97F4A7C15ull;
  std::uint64_t z = state_;
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
  z ^= z >> 31;
  return (static_cast<double>(z >> 11) + 0.5) * 0x1.0p-53;  // the 53 high bits, never 0 or 1
}

double NormalDeviates::next() {
  if (has_spare_) {
    has_spare_ = false;
    return spare_;
  }
  const double radius = std::sqrt(-2.0 * std::log(uniform())), angle = 2.0 * M_PI * uniform();
  spare_ = radius * std::sin(angle);
  has_spare_ = true;
  return radius * std::cos(angle);
}

double ensemble_analysis(EnsembleStates& states, const EnsembleObservations& predicted,
                         const ObservationVector& observed, const ObservationVector& sigma,
                         NormalDeviates& deviates) {
  const Eigen::Index members = states.rows(), count = observed.size();
  const double scale = 1.0 / static_cast<double>(members - 1);
  const auto state_mean = states.colwise().mean();
  const auto predicted_mean = predicted.colwise().mean();
  const EnsembleStates a = states.rowwise() - state_mean;
  const EnsembleObservations b = predicted.rowwise() - predicted_mean;
  using Square = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::ColMajor, ensemble_max_observations,
                               ensemble_max_observations>;
  Square c_yy = scale * b.transpose() * b;
  c_yy.diagonal() += sigma.cwiseProduct(sigma);
  // Not positive definite: every sigma^2 underflowed where the members' predictions agree.
  const Eigen::LLT<Square> factor(c_yy);
  if (factor.info() != Eigen::Success) return NAN;
  // K^T = C_yy^-1 C_zy^T (m x n).
  using Gain = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::ColMajor, ensemble_max_observations,
                             ensemble_max_state>;
  const Gain gain_t = factor.solve(Gain(scale * b.transpose() * a));

  // The perturbations, centred so that they move the ensemble's mean by nothing on average.
  EnsembleObservations perturbation(members, count);
  for (Eigen::Index j = 0; j < members; ++j) {
    for (Eigen::Index k = 0; k < count; ++k) perturbation(j, k) = deviates.next();
  }
  perturbation.rowwise() -= perturbation.colwise().mean().eval();
  EnsembleObservations innovation(members, count);
  for (Eigen::Index j = 0; j < members; ++j) {
    innovation.row(j) = observed.transpose() + perturbation.row(j).cwiseProduct(sigma.transpose()) - predicted.row(j);
  }
  const ObservationVector mean_innovation = observed - predicted_mean.transpose();
  const double nis = mean_innovation.dot(factor.solve(mean_innovation));
  // An overflow (a sigma^2 or an innovation beyond the doubles, a gain of 0 times an infinite
  // innovation) leaves the states as they were.
  const EnsembleStates updated = states + innovation * gain_t;
  if (!std::isfinite(nis) || !updated.allFinite()) return NAN;
  states = updated;
  return nis;
}

double inflate_to_innovation(EnsembleStates& states, EnsembleObservations& predicted, const ObservationVector& observed,
                             const ObservationVector& sigma, double most) {
  const Eigen::Index members = states.rows();
  const auto predicted_mean = predicted.colwise().mean().eval();
  const double innovation = (observed.transpose() - predicted_mean).squaredNorm();
  const double spread = (predicted.rowwise() - predicted_mean).squaredNorm() / static_cast<double>(members - 1);
  const double wanted = spread > 0.0 ? (innovation - sigma.squaredNorm()) / spread : 1.0;
  const double lambda = std::sqrt(std::clamp(wanted, 1.0, most * most));
  if (lambda > 1.0) {
    const auto state_mean = states.colwise().mean().eval();
    states = ((states.rowwise() - state_mean) * lambda).rowwise() + state_mean;
    predicted = ((predicted.rowwise() - predicted_mean) * lambda).rowwise() + predicted_mean;
  }
  return lambda;
}

}  // namespace suffusion
