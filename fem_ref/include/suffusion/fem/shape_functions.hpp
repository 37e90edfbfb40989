// Shape functions of the mixed plane-strain element on the reference square [-1, 1]^2:
// the 8-node serendipity quadrilateral for the displacement and the 4-node bilinear one for
// the pore pressure (thesis Eq 7.18: N_2 and N_1), with the Gauss rules that integrate them.
//
// Local node order, counter-clockwise: corners 0 (-1,-1), 1 (1,-1), 2 (1,1), 3 (-1,1), then
// the mid-side nodes 4 (edge 0-1), 5 (1-2), 6 (2-3), 7 (3-0). The corner nodes carry the
// pressure-like fields.
#pragma once

#include <Eigen/Core>
#include <array>
#include <vector>

namespace suffusion::fem {

using Vector8 = Eigen::Matrix<double, 8, 1>;
using Vector4 = Eigen::Vector4d;
using Gradients8 = Eigen::Matrix<double, 2, 8>;  // rows d/dxi, d/deta
using Gradients4 = Eigen::Matrix<double, 2, 4>;
using NodeCoordinates = Eigen::Matrix<double, 2, 8>;  // an element's node x, y [m] as columns

// Reference coordinates of the local nodes.
const std::array<Eigen::Vector2d, 8>& reference_nodes();

Vector8 serendipity8(const Eigen::Vector2d& xi);
Gradients8 serendipity8_gradients(const Eigen::Vector2d& xi);
Vector4 bilinear4(const Eigen::Vector2d& xi);
Gradients4 bilinear4_gradients(const Eigen::Vector2d& xi);

// The isoparametric map at a reference point: the position and det(d x / d xi).
Eigen::Vector2d mapped_position(const NodeCoordinates& x_m, const Eigen::Vector2d& xi);
double jacobian_determinant(const NodeCoordinates& x_m, const Eigen::Vector2d& xi);

struct QuadraturePoint {
  Eigen::Vector2d xi;
  double weight;
};
// The n x n Gauss-Legendre rule on the square (n = 1, 2, 3): exact for polynomials of degree
// 2n - 1 in each coordinate (3 x 3 integrates the serendipity stiffness exactly on
// parallelograms). Tables built once: no allocation in the assembly loop.
const std::vector<QuadraturePoint>& gauss_square(int n);
// The index in gauss_square(n) of the point nearest to the reference point xi.
int nearest_gauss_point(int n, const Eigen::Vector2d& xi);
// The n-point rule on [-1, 1] (point, weight), for edges.
const std::vector<std::pair<double, double>>& gauss_line(int n);

}  // namespace suffusion::fem
