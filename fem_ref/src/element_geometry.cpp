#include "suffusion/fem/element_geometry.hpp"

#include <Eigen/LU>

#include "suffusion/fem/inverted_element.hpp"

namespace suffusion::fem {

PointGeometry point_geometry(const NodeCoordinates& x_m, const Eigen::Vector2d& xi) {
  const Gradients8 dN_dxi = serendipity8_gradients(xi);
  const Eigen::Matrix2d J = dN_dxi * x_m.transpose();  // J(i, j) = d x_j / d xi_i
  const double det = J.determinant();
  if (!(det > 0.0)) throw InvertedElement(det);
  const Eigen::Matrix2d J_inv = J.inverse();
  return {J_inv * dN_dxi, J_inv * bilinear4_gradients(xi), det};
}

StrainMatrix strain_matrix(const Eigen::Matrix<double, 2, 8>& dN) {
  StrainMatrix B = StrainMatrix::Zero();
  for (int a = 0; a < 8; ++a) {
    B(0, 2 * a) = dN(0, a);
    B(1, 2 * a + 1) = dN(1, a);
    B(2, 2 * a) = dN(1, a);
    B(2, 2 * a + 1) = dN(0, a);
  }
  return B;
}

}  // namespace suffusion::fem
