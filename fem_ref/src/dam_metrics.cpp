#include "suffusion/fem/dam_metrics.hpp"

#include <algorithm>
#include <limits>

namespace suffusion::fem {

double time_to_fraction(const std::vector<double>& t_s, const std::vector<double>& v, double fraction) {
  const double change = v.back() - v.front();
  if (change == 0.0) return std::numeric_limits<double>::quiet_NaN();
  for (std::size_t k = 1; k < v.size(); ++k) {
    const double now = (v[k] - v.front()) / change;
    if (now < fraction) continue;
    const double before = (v[k - 1] - v.front()) / change;
    return t_s[k - 1] + (fraction - before) / (now - before) * (t_s[k] - t_s[k - 1]);
  }
  return t_s.back();
}

double eroded_level(double initial_fines_content, double residual_fines_content) {
  return initial_fines_content - 0.25 * (initial_fines_content - residual_fines_content);
}

ErodedZone eroded_zone(const Mesh& mesh, const std::vector<double>& fines, double level,
                       const Eigen::Vector2d& seepage_point_m) {
  const std::vector<bool> corner = mesh.corner_nodes();
  double eroded = 0.0, corners = 0.0, reach = 0.0;
  for (std::size_t n = 0; n < mesh.node_count(); ++n) {
    if (!corner[n]) continue;
    ++corners;
    if (fines[n] < level) {
      ++eroded;
      reach = std::max(reach, (mesh.nodes_m[n] - seepage_point_m).norm());
    }
  }
  return {eroded / corners, reach};
}

double ratio_to_eroded_zone(const Mesh& mesh, const std::vector<double>& field, const std::vector<double>& fines,
                            double level, const std::function<bool(const Eigen::Vector2d&)>& near) {
  const std::vector<bool> corner = mesh.corner_nodes();
  double zone_sum = 0.0, zone_count = 0.0, near_sum = 0.0, near_count = 0.0;
  for (std::size_t n = 0; n < mesh.node_count(); ++n) {
    if (!corner[n]) continue;
    if (fines[n] < level) {
      zone_sum += field[n];
      ++zone_count;
    }
    if (near(mesh.nodes_m[n])) {
      near_sum += field[n];
      ++near_count;
    }
  }
  const double zone_mean = zone_count > 0.0 ? zone_sum / zone_count : 0.0;
  return zone_mean > 0.0 && near_count > 0.0 ? near_sum / near_count / zone_mean : 0.0;
}

double path_ratio(const Mesh& mesh, const std::vector<double>& field, const std::vector<double>& fines, double level,
                  const Eigen::Vector2d& seepage_point_m, const Eigen::Vector2d& end_m) {
  const Eigen::Vector2d path = end_m - seepage_point_m;
  return ratio_to_eroded_zone(mesh, field, fines, level, [&](const Eigen::Vector2d& x) {
    const double along = std::clamp((x - seepage_point_m).dot(path) / path.squaredNorm(), 0.0, 1.0);
    return (x - seepage_point_m - along * path).norm() <= 1.0;
  });
}

}  // namespace suffusion::fem
