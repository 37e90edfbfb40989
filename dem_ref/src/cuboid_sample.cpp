#include "suffusion/dem/cuboid_sample.hpp"

#include <algorithm>
#include <stdexcept>

namespace suffusion::dem {

std::vector<PlaneWall> cuboid_walls(const Eigen::Vector3d& lower_m, const Eigen::Vector3d& upper_m) {
  std::vector<PlaneWall> walls(6);
  for (int a = 0; a < 3; ++a) {
    PlaneWall& below = walls[static_cast<std::size_t>(2 * a)];
    PlaneWall& above = walls[static_cast<std::size_t>(2 * a + 1)];
    below.point_m = lower_m;
    below.normal = Eigen::Vector3d::Unit(a);
    above.point_m = upper_m;
    above.normal = -Eigen::Vector3d::Unit(a);
  }
  return walls;
}

namespace {

void require_cuboid(const std::vector<PlaneWall>& walls) {
  bool faces = walls.size() >= 6;
  for (int a = 0; faces && a < 3; ++a) {
    faces = walls[static_cast<std::size_t>(2 * a)].normal == Eigen::Vector3d::Unit(a) &&
            walls[static_cast<std::size_t>(2 * a + 1)].normal == -Eigen::Vector3d::Unit(a);
  }
  if (!faces) throw std::invalid_argument("cuboid sample: the first six walls must be those of cuboid_walls()");
}

const PlaneWall& wall_of(const std::vector<PlaneWall>& walls, int axis, int side) {
  return walls[static_cast<std::size_t>(2 * axis + side)];
}

}  // namespace

Eigen::Vector3d cuboid_lower_m(const std::vector<PlaneWall>& walls) {
  require_cuboid(walls);
  return {wall_of(walls, 0, 0).point_m.x(), wall_of(walls, 1, 0).point_m.y(), wall_of(walls, 2, 0).point_m.z()};
}

Eigen::Vector3d cuboid_size_m(const std::vector<PlaneWall>& walls) {
  require_cuboid(walls);
  Eigen::Vector3d size;
  for (int a = 0; a < 3; ++a) size[a] = wall_of(walls, a, 1).point_m[a] - wall_of(walls, a, 0).point_m[a];
  return size;
}

Eigen::Vector3d cuboid_face_areas_m2(const std::vector<PlaneWall>& walls) {
  const Eigen::Vector3d s = cuboid_size_m(walls);
  return {s.y() * s.z(), s.x() * s.z(), s.x() * s.y()};
}

double cuboid_face_stress_Pa(const std::vector<PlaneWall>& walls, Face face) {
  const auto w = static_cast<int>(face);
  return wall_of(walls, w / 2, w % 2).normal_force_N / cuboid_face_areas_m2(walls)[w / 2];
}

Eigen::Vector3d cuboid_stress_Pa(const std::vector<PlaneWall>& walls) {
  const Eigen::Vector3d areas = cuboid_face_areas_m2(walls);
  Eigen::Vector3d stress;
  for (int a = 0; a < 3; ++a) {
    stress[a] = 0.5 * (wall_of(walls, a, 0).normal_force_N + wall_of(walls, a, 1).normal_force_N) / areas[a];
  }
  return stress;
}

CuboidSample::CuboidSample(std::vector<PlaneWall>& walls) : walls_(walls) { require_cuboid(walls); }

void CuboidSample::servo(const Eigen::Vector3d& stress_Pa, const Eigen::Matrix<bool, 3, 1>& servoed,
                         double max_speed_m_s, double band, double relaxation) {
  band_ = band;
  relaxation_ = relaxation;
  for (int a = 0; a < 3; ++a) {
    for (int side = 0; side < 2; ++side) {
      PlaneWall& w = walls_[static_cast<std::size_t>(2 * a + side)];
      w.velocity_m_s.setZero();
      w.servo.reset();
      if (servoed[a]) {
        if (!(stress_Pa[a] > 0.0)) throw std::invalid_argument("cuboid sample: a servo target stress must be > 0 Pa");
        w.servo = StressServo{stress_Pa[a], 0.0, 0.0, max_speed_m_s};
      }
    }
  }
}

void CuboidSample::update_servos(double time_step_s) {
  const Eigen::Vector3d areas = cuboid_face_areas_m2(walls_);
  for (std::size_t w = 0; w < 6; ++w) {
    if (!walls_[w].servo) continue;
    StressServo& s = *walls_[w].servo;
    s.area_m2 = areas[static_cast<int>(w / 2)];
    s.gain_m_per_s_Pa = s.max_speed_m_s / (band_ * s.target_stress_Pa);
    const double stiffness = walls_[w].contact_stiffness_N_m;
    if (stiffness > 0.0) s.gain_m_per_s_Pa = std::min(s.gain_m_per_s_Pa, relaxation_ * s.area_m2 / (stiffness * time_step_s));
  }
}

void CuboidSample::stop() {
  for (std::size_t w = 0; w < 6; ++w) {
    walls_[w].servo.reset();
    walls_[w].velocity_m_s.setZero();
  }
}

}  // namespace suffusion::dem
