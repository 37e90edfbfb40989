// The spheres of a DEM system, structure of arrays: what each grain is (radius, mass, moment of
// inertia, coarse or fine) and its state (position, velocity, angular velocity) with the force
// and torque of the current step. SI units.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <vector>

namespace suffusion::dem {

enum class Grain : std::uint8_t { coarse = 0, fine = 1 };

struct Particles {
  std::vector<Eigen::Vector3d> position_m;
  std::vector<Eigen::Vector3d> velocity_m_s;
  std::vector<Eigen::Vector3d> angular_velocity_rad_s;
  std::vector<Eigen::Vector3d> force_N;
  std::vector<Eigen::Vector3d> torque_Nm;
  std::vector<double> radius_m;
  std::vector<double> mass_kg;
  std::vector<double> inertia_kg_m2;  // 2/5 m r^2
  std::vector<Grain> grain;

  std::size_t size() const { return radius_m.size(); }
  // A sphere of `radius_m` and `density_kg_m3` at rest at `position`; returns its index.
  std::size_t add(const Eigen::Vector3d& position, double radius_m, double density_kg_m3, Grain grain,
                  const Eigen::Vector3d& velocity = Eigen::Vector3d::Zero());
};

}  // namespace suffusion::dem
