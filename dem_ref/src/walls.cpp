#include "suffusion/dem/walls.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>

namespace suffusion::dem {

Eigen::Vector3d PlaneWall::nearest_solid_point(const Eigen::Vector3d& x) const {
  const Eigen::Vector3d in_plane = x - distance(x) * normal;
  if (!sieve) return in_plane;
  Eigen::Index least = 0;
  normal.cwiseAbs().minCoeff(&least);
  const Eigen::Vector3d u = normal.cross(Eigen::Vector3d::Unit(least)).normalized();
  const Eigen::Vector3d v = normal.cross(u);
  const Eigen::Vector3d offset = in_plane - point_m;
  const double pitch = sieve->pitch_m;
  const double opening = sieve->opening_m;
  // Coordinates within the lattice cell; the opening spans [0, opening) on both axes.
  const double a = offset.dot(u), b = offset.dot(v);
  const double cell_a = std::floor(a / pitch) * pitch, cell_b = std::floor(b / pitch) * pitch;
  const double ua = a - cell_a, vb = b - cell_b;
  if (ua >= opening || vb >= opening) return in_plane;  // over a bar
  // Over an opening: the nearest point of its boundary.
  const double to_edge_a = std::min(ua, opening - ua), to_edge_b = std::min(vb, opening - vb);
  double na = ua, nb = vb;
  if (to_edge_a <= to_edge_b) {
    na = ua < opening - ua ? 0.0 : opening;
  } else {
    nb = vb < opening - vb ? 0.0 : opening;
  }
  return point_m + (cell_a + na) * u + (cell_b + nb) * v;
}

}  // namespace suffusion::dem
