#include "suffusion/fem/critical_state_skeleton.hpp"

#include "suffusion/predictor/critical_state_tensor.hpp"

namespace suffusion::fem {

Eigen::Matrix3d compression_tensor(const Eigen::Vector3d& s, double s_zz) {
  Eigen::Matrix3d compression;
  compression << -s[0], -s[2], 0.0, -s[2], -s[1], 0.0, 0.0, 0.0, -s_zz;
  return compression;
}

SkeletonTangent critical_state_tangent(const CriticalStateParams& params, const Eigen::Vector3d& s,
                                       double s_zz, double void_ratio, double fines_content,
                                       double minimum_mean_stress_Pa) {
  Eigen::Matrix3d compression = compression_tensor(s, s_zz);
  const double mean = compression.trace() / 3.0;
  if (mean < minimum_mean_stress_Pa) compression += (minimum_mean_stress_Pa - mean) * Eigen::Matrix3d::Identity();
  SkeletonTangent C;
  for (int j = 0; j < 3; ++j) {
    Eigen::Matrix3d strain = Eigen::Matrix3d::Zero();  // a unit in-plane strain, tension positive
    if (j < 2) {
      strain(j, j) = 1.0;
    } else {
      strain(0, 1) = strain(1, 0) = 0.5;  // gamma_xy = 1
    }
    // d sigma (tension positive) = -T(-d eps) = T d eps: the tangent T is linear.
    const Eigen::Matrix3d d = stress_increment(params, compression, void_ratio, fines_content, strain);
    C.col(j) << d(0, 0), d(1, 1), d(0, 1), d(2, 2);
  }
  return C;
}

}  // namespace suffusion::fem
