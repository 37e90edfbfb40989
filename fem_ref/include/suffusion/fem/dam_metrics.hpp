// What the dam's run file summarises (dam_run.hpp): the eroded zone and where the plastic shear
// strain concentrates at an output day, and how long the watched series take to change. The
// fields are per node, read at the corner nodes.
#pragma once

#include <Eigen/Core>
#include <functional>
#include <vector>

#include "suffusion/fem/mesh.hpp"

namespace suffusion::fem {

// The first time [s] at which a series has gone `fraction` of the way from its first value to
// its last (linear between rows); NaN for a series that does not change.
double time_to_fraction(const std::vector<double>& t_s, const std::vector<double>& v, double fraction);

// f_c0 - (f_c0 - f_rhs)/4: below it a node counts as eroded.
double eroded_level(double initial_fines_content, double residual_fines_content);

// The eroded zone: corner nodes whose f_c is below eroded_level; its share of the corner
// nodes and its reach, the largest distance of such a node from the seepage point.
struct ErodedZone {
  double node_share;
  double reach_m;
};
ErodedZone eroded_zone(const Mesh& mesh, const std::vector<double>& fines, double eroded_level,
                       const Eigen::Vector2d& seepage_point_m);

// The mean of a corner-node field over the nodes `near` accepts, over its mean in the eroded
// zone; 0 when either set is empty or the zone's mean is not positive.
double ratio_to_eroded_zone(const Mesh& mesh, const std::vector<double>& field, const std::vector<double>& fines,
                            double eroded_level, const std::function<bool(const Eigen::Vector2d&)>& near);

// Localisation along a path of thesis Fig 7.6: ratio_to_eroded_zone of the corner nodes within
// 1 m of the straight path from the seepage point to `end_m`. Above 1 the field concentrates
// along the path, as a shear band does.
double path_ratio(const Mesh& mesh, const std::vector<double>& field, const std::vector<double>& fines,
                  double eroded_level, const Eigen::Vector2d& seepage_point_m, const Eigen::Vector2d& end_m);

}  // namespace suffusion::fem
