// The contacts of a DEM state, as DemSystem::contact_list() enumerates them for analysis
// (suffusion/dem/analysis.hpp): every touching sphere-sphere pair once, and every sphere-wall
// contact, with the forces of the contact law evaluated on the current positions and
// velocities (the force loop's kinematics and contact radii, on copies of the contact
// histories with dt = 0: nothing in the system changes). SI units.
#pragma once

#include <Eigen/Core>
#include <cstddef>
#include <vector>

namespace suffusion::dem {

// A touching pair of spheres i and j (each pair once; i is the pair's owner in the Verlet
// list, the larger sphere).
struct SphereContact {
  std::size_t i = 0;
  std::size_t j = 0;
  Eigen::Vector3d normal = Eigen::Vector3d::Zero();    // unit, from j to i
  Eigen::Vector3d branch_m = Eigen::Vector3d::Zero();  // x_i - x_j, to the nearest periodic image
  double overlap_m = 0.0;                              // r_i + r_j - |x_i - x_j| > 0
  double normal_force_N = 0.0;                         // F_n on i along the normal (push > 0)
  Eigen::Vector3d tangential_force_N = Eigen::Vector3d::Zero();  // on i
  // The whole contact force on i (j gets the opposite).
  Eigen::Vector3d force_N() const { return normal_force_N * normal + tangential_force_N; }
};

// A sphere touching a wall (a sieve wall: its solid part nearest the sphere's centre).
struct WallContact {
  std::size_t sphere = 0;
  std::size_t wall = 0;                                 // index into DemSystem::walls()
  Eigen::Vector3d normal = Eigen::Vector3d::Zero();     // unit, from the wall to the sphere
  Eigen::Vector3d point_m = Eigen::Vector3d::Zero();    // contact point, on the wall
  Eigen::Vector3d branch_m = Eigen::Vector3d::Zero();   // x_sphere - point (as SphereContact::branch_m: towards the body the force acts on)
  double overlap_m = 0.0;
  double normal_force_N = 0.0;                          // F_n on the sphere along the normal (push > 0)
  Eigen::Vector3d force_N = Eigen::Vector3d::Zero();    // the whole force on the sphere
};

struct ContactList {
  std::vector<SphereContact> spheres;
  std::vector<WallContact> walls;
};

}  // namespace suffusion::dem
