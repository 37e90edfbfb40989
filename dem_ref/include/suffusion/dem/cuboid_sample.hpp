// A sample held by six plane walls, the faces of an axis-aligned cuboid (thesis §3.2.1: "the
// soils are confined and loaded by six rigid walls"). Walls 2a and 2a + 1 bound axis a from
// below and above; the flow and the axial direction are z. Stresses are compression positive:
// the mean normal force of an axis' two walls over the face area between the other walls.
#pragma once

#include <Eigen/Core>
#include <vector>

#include "suffusion/dem/walls.hpp"

namespace suffusion::dem {

enum class Face { x_lower = 0, x_upper, y_lower, y_upper, z_lower, z_upper };

std::vector<PlaneWall> cuboid_walls(const Eigen::Vector3d& lower_m, const Eigen::Vector3d& upper_m);

// What follows from the positions and forces of the first six walls, those of cuboid_walls()
// (throws std::invalid_argument when they are not).
Eigen::Vector3d cuboid_lower_m(const std::vector<PlaneWall>& walls);   // the corner at the lower walls
Eigen::Vector3d cuboid_size_m(const std::vector<PlaneWall>& walls);
Eigen::Vector3d cuboid_face_areas_m2(const std::vector<PlaneWall>& walls);  // faces normal to x, y, z
Eigen::Vector3d cuboid_stress_Pa(const std::vector<PlaneWall>& walls);      // sigma_xx, yy, zz
double cuboid_face_stress_Pa(const std::vector<PlaneWall>& walls, Face face);  // one wall's

// Control of those walls.
class CuboidSample {
 public:
  explicit CuboidSample(std::vector<PlaneWall>& walls);

  PlaneWall& wall(Face face) { return walls_[static_cast<std::size_t>(face)]; }
  Eigen::Vector3d size_m() const { return cuboid_size_m(walls_); }
  double volume_m3() const { return size_m().prod(); }
  Eigen::Vector3d stress_Pa() const { return cuboid_stress_Pa(walls_); }

  // Servo both walls of each axis with `servoed[a]` to stress[a]; the others stand still.
  // The gain is the smaller of two: a stress error of `band` times the target moves the wall
  // at max_speed; and, the stable servo of PFC, a step moves the wall by `relaxation` times
  // the distance that would cancel the force error, F_error / K, K the summed contact
  // stiffness on the wall (relaxation < 1 keeps the wall from bouncing on its contacts).
  void servo(const Eigen::Vector3d& stress_Pa, const Eigen::Matrix<bool, 3, 1>& servoed, double max_speed_m_s,
             double band = 0.1, double relaxation = 0.5);
  // The gains and areas from the current state: call after every step.
  void update_servos(double time_step_s);
  void stop();  // every wall still, no servo

 private:
  std::vector<PlaneWall>& walls_;
  double band_ = 0.1;
  double relaxation_ = 0.5;
};

}  // namespace suffusion::dem
