// What both mixed elements need at a reference point of the isoparametric map: the physical
// gradients of the 8-node and 4-node functions, det J, and the plane-strain strain matrix.
#pragma once

#include <Eigen/Core>

#include "suffusion/fem/shape_functions.hpp"

namespace suffusion::fem {

using StrainMatrix = Eigen::Matrix<double, 3, 16>;  // Voigt strain (xx, yy, 2 xy) from u_x0, u_y0, ...

struct PointGeometry {
  Eigen::Matrix<double, 2, 8> displacement_gradients;  // d N_u / d(x, y)
  Gradients4 corner_gradients;                         // d N_p / d(x, y)
  double det_J;
};

// Throws InvertedElement for det J <= 0 (an element inverted by the deformation's input),
// which names neither the element nor the time: its callers add them.
PointGeometry point_geometry(const NodeCoordinates& x_m, const Eigen::Vector2d& xi);
StrainMatrix strain_matrix(const Eigen::Matrix<double, 2, 8>& dN);

// m of thesis Eq 7.26: the volumetric strain is m^T eps.
inline const Eigen::Vector3d m_voigt{1.0, 1.0, 0.0};

}  // namespace suffusion::fem
