#include "suffusion/fem/shape_functions.hpp"

#include <Eigen/LU>
#include <cmath>
#include <stdexcept>
#include <string>

#include "suffusion/assert.hpp"

namespace suffusion::fem {

const std::array<Eigen::Vector2d, 8>& reference_nodes() {
  static const std::array<Eigen::Vector2d, 8> nodes{
      Eigen::Vector2d(-1, -1), Eigen::Vector2d(1, -1), Eigen::Vector2d(1, 1), Eigen::Vector2d(-1, 1),
      Eigen::Vector2d(0, -1),  Eigen::Vector2d(1, 0),  Eigen::Vector2d(0, 1), Eigen::Vector2d(-1, 0)};
  return nodes;
}

Vector8 serendipity8(const Eigen::Vector2d& xi) {
  const double r = xi.x(), s = xi.y();
  Vector8 n;
  for (int a = 0; a < 4; ++a) {
    const double ra = reference_nodes()[a].x(), sa = reference_nodes()[a].y();
    n[a] = 0.25 * (1 + ra * r) * (1 + sa * s) * (ra * r + sa * s - 1);
  }
  n[4] = 0.5 * (1 - r * r) * (1 - s);
  n[5] = 0.5 * (1 + r) * (1 - s * s);
  n[6] = 0.5 * (1 - r * r) * (1 + s);
  n[7] = 0.5 * (1 - r) * (1 - s * s);
  return n;
}

Gradients8 serendipity8_gradients(const Eigen::Vector2d& xi) {
  const double r = xi.x(), s = xi.y();
  Gradients8 g;
  for (int a = 0; a < 4; ++a) {
    const double ra = reference_nodes()[a].x(), sa = reference_nodes()[a].y();
    g(0, a) = 0.25 * ra * (1 + sa * s) * (2 * ra * r + sa * s);
    g(1, a) = 0.25 * sa * (1 + ra * r) * (ra * r + 2 * sa * s);
  }
  g(0, 4) = -r * (1 - s);
  g(1, 4) = -0.5 * (1 - r * r);
  g(0, 5) = 0.5 * (1 - s * s);
  g(1, 5) = -(1 + r) * s;
  g(0, 6) = -r * (1 + s);
  g(1, 6) = 0.5 * (1 - r * r);
  g(0, 7) = -0.5 * (1 - s * s);
  g(1, 7) = -(1 - r) * s;
  return g;
}

Vector4 bilinear4(const Eigen::Vector2d& xi) {
  Vector4 n;
  for (int a = 0; a < 4; ++a) {
    n[a] = 0.25 * (1 + reference_nodes()[a].x() * xi.x()) * (1 + reference_nodes()[a].y() * xi.y());
  }
  return n;
}

Gradients4 bilinear4_gradients(const Eigen::Vector2d& xi) {
  Gradients4 g;
  for (int a = 0; a < 4; ++a) {
    const double ra = reference_nodes()[a].x(), sa = reference_nodes()[a].y();
    g(0, a) = 0.25 * ra * (1 + sa * xi.y());
    g(1, a) = 0.25 * sa * (1 + ra * xi.x());
  }
  return g;
}

Eigen::Vector2d mapped_position(const NodeCoordinates& x_m, const Eigen::Vector2d& xi) {
  return x_m * serendipity8(xi);
}

double jacobian_determinant(const NodeCoordinates& x_m, const Eigen::Vector2d& xi) {
  return Eigen::Matrix2d(serendipity8_gradients(xi) * x_m.transpose()).determinant();
}

const std::vector<std::pair<double, double>>& gauss_line(int n) {
  static const std::vector<std::pair<double, double>> rules[3] = {
      {{0.0, 2.0}},
      {{-1.0 / std::sqrt(3.0), 1.0}, {1.0 / std::sqrt(3.0), 1.0}},
      {{-std::sqrt(0.6), 5.0 / 9.0}, {0.0, 8.0 / 9.0}, {std::sqrt(0.6), 5.0 / 9.0}}};
  if (n < 1 || n > 3) throw std::invalid_argument("Gauss rule of " + std::to_string(n) + " points: 1, 2 or 3 are available");
  return rules[n - 1];
}

const std::vector<QuadraturePoint>& gauss_square(int n) {
  static const auto square = [](int m) {
    std::vector<QuadraturePoint> points;
    for (const auto& [x, wx] : gauss_line(m)) {
      for (const auto& [y, wy] : gauss_line(m)) {
        SUFFUSION_ASSERT(wx * wy > 0.0, "Gauss weight %g of the %d-point rule", wx * wy, m);
        points.push_back({Eigen::Vector2d(x, y), wx * wy});
      }
    }
    return points;
  };
  static const std::vector<QuadraturePoint> rules[3] = {square(1), square(2), square(3)};
  if (n < 1 || n > 3) throw std::invalid_argument("Gauss rule of " + std::to_string(n) + " points: 1, 2 or 3 are available");
  return rules[n - 1];
}

int nearest_gauss_point(int n, const Eigen::Vector2d& xi) {
  const std::vector<QuadraturePoint>& points = gauss_square(n);
  std::size_t nearest = 0;
  for (std::size_t k = 1; k < points.size(); ++k) {
    if ((points[k].xi - xi).squaredNorm() < (points[nearest].xi - xi).squaredNorm()) nearest = k;
  }
  return static_cast<int>(nearest);
}

}  // namespace suffusion::fem
