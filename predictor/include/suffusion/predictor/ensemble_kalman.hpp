// The analysis step of the stochastic ensemble Kalman filter (Evensen 2003, perturbed
// observations), the part of the filter that does not know its model. M members each hold a
// state z_j (n values: parameters and model states) and predict the observations y_j (m
// values) of one reading d with independent errors sigma:
//
//   A = Z - mean(Z),  B = Y - mean(Y)                 anomalies (members in rows)
//   C_yy = B^T B / (M - 1) + diag(sigma^2),  C_zy = A^T B / (M - 1)
//   z_j += C_zy C_yy^-1 (d + sigma .* e_j - y_j)       e_j ~ N(0, 1), centred over the members
//
// and the normalised innovation squared of the ensemble mean, NIS = (d - mean(Y))^T C_yy^-1
// (d - mean(Y)), chi-square with m degrees of freedom while model and sensors agree. Fixed
// capacities keep every matrix on the stack: no allocation.
#pragma once

#include <Eigen/Core>
#include <cstdint>

namespace suffusion {

inline constexpr int ensemble_max_members = 64;
inline constexpr int ensemble_max_state = 20;  // the dam's 4 multipliers and 16 cells
inline constexpr int ensemble_max_observations = 16;

using EnsembleStates = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::ColMajor, ensemble_max_members,
                                     ensemble_max_state>;
using EnsembleObservations = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::ColMajor,
                                           ensemble_max_members, ensemble_max_observations>;
using ObservationVector = Eigen::Matrix<double, Eigen::Dynamic, 1, Eigen::ColMajor, ensemble_max_observations, 1>;

// Standard normal deviates, the same on every machine (std::normal_distribution is not): a
// splitmix64 stream through Box-Muller.
class NormalDeviates {
 public:
  explicit NormalDeviates(std::uint64_t seed) : state_(seed) {}
  double next();
  std::uint64_t state() const { return state_; }  // to checkpoint; a copy resumes the stream

 private:
  double uniform();  // in (0, 1)
  std::uint64_t state_;
  double spare_ = 0.0;
  bool has_spare_ = false;
};

// Updates `states` (M x n) from `predicted` (M x m) and the reading `observed` with its
// `sigma` (m, each > 0), drawing the perturbations from `deviates`; returns the NIS. M >= 2.
// NaN, the states unchanged (`deviates` may have moved on), where the analysis has no finite
// result: C_yy not positive definite (sigma^2 underflowed to 0 where the members agree), or
// the NIS or an updated state beyond the doubles.
double ensemble_analysis(EnsembleStates& states, const EnsembleObservations& predicted,
                         const ObservationVector& observed, const ObservationVector& sigma,
                         NormalDeviates& deviates);

// Adaptive inflation from the innovation (Li, Kalnay and Miyoshi 2009, without their time
// smoothing): lambda^2 = (|d - mean(Y)|^2 - sum sigma^2) / sum_k var(Y_k), within [1, most^2],
// the spread the prior needs for its innovation to be as large as it is. Scales the anomalies of
// `states` and `predicted` about their means by lambda (before the analysis); returns lambda.
double inflate_to_innovation(EnsembleStates& states, EnsembleObservations& predicted, const ObservationVector& observed,
                             const ObservationVector& sigma, double most);

}  // namespace suffusion
