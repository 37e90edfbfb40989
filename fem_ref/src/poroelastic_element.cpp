#include "suffusion/fem/poroelastic_element.hpp"

#include "suffusion/fem/element_geometry.hpp"

namespace suffusion::fem {

ElementSystem poroelastic_element(const ElementCoordinates& x_m, const PoroelasticMaterial& material,
                                  const ElementVector& now, const ElementVector& old, double dt_s,
                                  const GaussPointStresses* initial_stress_Pa) {
  const Eigen::Matrix3d D = material.plane_strain_stiffness_Pa();
  const double alpha = material.biot_coefficient, S = material.storage_1_Pa;
  const double mobility = material.mobility_m2_Pa_s();
  Eigen::Matrix<double, 16, 16> K_uu = Eigen::Matrix<double, 16, 16>::Zero();
  Eigen::Matrix<double, 16, 4> Q = Eigen::Matrix<double, 16, 4>::Zero();  // int B^T m N_p
  Eigen::Matrix4d M = Eigen::Matrix4d::Zero(), H = Eigen::Matrix4d::Zero();
  Eigen::Matrix<double, 16, 1> initial_force = Eigen::Matrix<double, 16, 1>::Zero(), initial_magnitude = initial_force;
  const std::vector<QuadraturePoint>& points = gauss_square(3);
  for (std::size_t k = 0; k < points.size(); ++k) {
    const QuadraturePoint& q = points[k];
    const PointGeometry g = point_geometry(x_m, q.xi);
    const double w = q.weight * g.det_J;
    const StrainMatrix B = strain_matrix(g.displacement_gradients);
    const Vector4 Np = bilinear4(q.xi);
    K_uu.noalias() += w * B.transpose() * D * B;
    Q.noalias() += w * (B.transpose() * m_voigt) * Np.transpose();
    M.noalias() += w * Np * Np.transpose();
    H.noalias() += w * g.corner_gradients.transpose() * g.corner_gradients;
    if (initial_stress_Pa) {
      initial_force.noalias() += w * B.transpose() * (*initial_stress_Pa)[k];
      initial_magnitude.noalias() += w * B.cwiseAbs().transpose() * (*initial_stress_Pa)[k].cwiseAbs();
    }
  }
  ElementSystem out;
  out.jacobian.setZero();
  out.jacobian.topLeftCorner<16, 16>() = K_uu;
  out.jacobian.topRightCorner<16, 4>() = -alpha * Q;
  out.jacobian.bottomLeftCorner<4, 16>() = alpha * Q.transpose();
  out.jacobian.bottomRightCorner<4, 4>() = S * M + dt_s * mobility * H;
  const auto u = now.head<16>(), u_old = old.head<16>();
  const auto p = now.tail<4>(), p_old = old.tail<4>();
  out.residual.head<16>() = initial_force + K_uu * u - alpha * Q * p;
  out.residual.tail<4>() = alpha * Q.transpose() * (u - u_old) + S * M * (p - p_old) + dt_s * mobility * H * p;
  const Eigen::Matrix<double, 16, 4> Q_abs = alpha * Q.cwiseAbs();
  out.magnitude.head<16>() = initial_magnitude + K_uu.cwiseAbs() * u.cwiseAbs() + Q_abs * p.cwiseAbs();
  out.magnitude.tail<4>() = Q_abs.transpose() * (u - u_old).cwiseAbs() + S * M * (p - p_old).cwiseAbs() +
                            dt_s * mobility * H.cwiseAbs() * p.cwiseAbs();
  return out;
}

PointStress element_stress(const ElementCoordinates& x_m, const PoroelasticMaterial& material,
                           const ElementVector& now, const Eigen::Vector2d& xi) {
  const PointGeometry g = point_geometry(x_m, xi);
  PointStress s;
  s.effective_Pa = material.plane_strain_stiffness_Pa() * (strain_matrix(g.displacement_gradients) * now.head<16>());
  s.pore_pressure_Pa = bilinear4(xi).dot(now.tail<4>());
  s.total_Pa = s.effective_Pa - material.biot_coefficient * s.pore_pressure_Pa * m_voigt;
  return s;
}

}  // namespace suffusion::fem
