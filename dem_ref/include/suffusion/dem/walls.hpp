// Plane walls (infinite), velocity-controlled or servo-controlled to a target normal stress
// (thesis §3.2.2: the stress-controlled boundaries of sample preparation and of the drained
// triaxial test). A wall's normal points into the domain; spheres touch it from that side.
#pragma once

#include <Eigen/Core>
#include <optional>

namespace suffusion::dem {

// Servo: each step the wall moves along its normal at
//   v = clamp(gain * (sigma_measured - sigma_target), -max_speed, max_speed)
// (into the domain when the measured stress is below the target), with sigma = F_n / area.
struct StressServo {
  double target_stress_Pa = 0.0;
  double area_m2 = 0.0;
  double gain_m_per_s_Pa = 0.0;
  double max_speed_m_s = 0.0;
};

struct PlaneWall {
  Eigen::Vector3d point_m = Eigen::Vector3d::Zero();
  Eigen::Vector3d normal = Eigen::Vector3d::UnitZ();  // unit, into the domain
  Eigen::Vector3d velocity_m_s = Eigen::Vector3d::Zero();
  std::optional<StressServo> servo;
  // Of the last force evaluation: the total force the spheres exert on the wall, and its
  // component against the normal (compression positive).
  Eigen::Vector3d force_on_wall_N = Eigen::Vector3d::Zero();
  double normal_force_N = 0.0;

  // Signed distance of a point from the plane (positive on the domain side).
  double distance(const Eigen::Vector3d& x) const { return (x - point_m).dot(normal); }
};

}  // namespace suffusion::dem
