#include "suffusion/predictor/critical_state_tensor.hpp"

#include <algorithm>
#include <cmath>

namespace suffusion {

namespace {
const double sqrt_two_thirds = std::sqrt(2.0 / 3.0);
}

StressInvariants invariants(const Eigen::Matrix3d& sigma) {
  const double p = sigma.trace() / 3.0;
  const Eigen::Matrix3d s = sigma - p * Eigen::Matrix3d::Identity();
  return {p, std::sqrt(1.5 * s.cwiseProduct(s).sum())};
}

Eigen::Matrix3d stress_increment(const CriticalStateParams& params, const Eigen::Matrix3d& sigma,
                                 double void_ratio, double fines_content,
                                 const Eigen::Matrix3d& d_strain) {
  const Eigen::Matrix3d identity = Eigen::Matrix3d::Identity();
  const StressInvariants inv = invariants(sigma);
  const double d_eps_v = d_strain.trace();
  const Eigen::Matrix3d d_e = d_strain - d_eps_v / 3.0 * identity;

  // The deviatoric direction: of the stress, or of the strain increment from an isotropic state.
  Eigen::Matrix3d n = sigma - inv.mean_stress_Pa * identity;
  double norm = n.norm();
  if (norm <= 1e-12 * inv.mean_stress_Pa) {
    n = d_e;
    norm = n.norm();
  }
  if (norm > 0.0) n /= norm;
  const double n_de = n.cwiseProduct(d_e).sum();
  const double d_eps_d = sqrt_two_thirds * n_de;

  const SoilState state{void_ratio, fines_content, inv.mean_stress_Pa, inv.deviatoric_stress_Pa};
  const InvariantTangent t = invariant_tangent(params, state);
  const double dp = t.p_v * d_eps_v + t.p_d * d_eps_d;
  const double dq = t.q_v * d_eps_v + t.q_d * d_eps_d;
  const double shear = elastic_moduli(params, state).shear_Pa;
  return dp * identity + sqrt_two_thirds * dq * n + 2.0 * shear * (d_e - n_de * n);
}

Eigen::Matrix3d within_peak_strength(const CriticalStateParams& params, const Eigen::Matrix3d& sigma,
                                     double void_ratio, double fines_content, double floor_Pa) {
  const StressInvariants inv = invariants(sigma);
  const double mean_Pa = std::max(inv.mean_stress_Pa, floor_Pa);
  const SoilState state{void_ratio, fines_content, mean_Pa, inv.deviatoric_stress_Pa};
  const double strength_Pa = strength_ratios(params, state).peak * mean_Pa;
  if (inv.deviatoric_stress_Pa <= strength_Pa) return sigma;
  const Eigen::Matrix3d identity = Eigen::Matrix3d::Identity();
  return inv.mean_stress_Pa * identity +
         (strength_Pa / inv.deviatoric_stress_Pa) * (sigma - inv.mean_stress_Pa * identity);
}

double mobilised_strength(const CriticalStateParams& params, const Eigen::Matrix3d& sigma, double void_ratio,
                          double fines_content, double floor_Pa) {
  const StressInvariants inv = invariants(sigma);
  const double mean_Pa = std::max(inv.mean_stress_Pa, floor_Pa);
  const SoilState state{void_ratio, fines_content, mean_Pa, inv.deviatoric_stress_Pa};
  return inv.deviatoric_stress_Pa / (strength_ratios(params, state).peak * mean_Pa);
}

}  // namespace suffusion
