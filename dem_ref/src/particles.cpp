#include "suffusion/dem/particles.hpp"

#include <numbers>

namespace suffusion::dem {

std::size_t Particles::add(const Eigen::Vector3d& position, double radius, double density, Grain kind,
                           const Eigen::Vector3d& velocity) {
  using std::numbers::pi;
  const double mass = density * 4.0 / 3.0 * pi * radius * radius * radius;
  position_m.push_back(position);
  velocity_m_s.push_back(velocity);
  angular_velocity_rad_s.push_back(Eigen::Vector3d::Zero());
  force_N.push_back(Eigen::Vector3d::Zero());
  torque_Nm.push_back(Eigen::Vector3d::Zero());
  external_force_N.push_back(Eigen::Vector3d::Zero());
  radius_m.push_back(radius);
  mass_kg.push_back(mass);
  inertia_kg_m2.push_back(0.4 * mass * radius * radius);
  grain.push_back(kind);
  id.push_back(id.size());
  return size() - 1;
}

void Particles::reorder(const std::vector<std::size_t>& order) {
  for (auto* array : {&position_m, &velocity_m_s, &angular_velocity_rad_s, &force_N, &torque_Nm, &external_force_N}) {
    *array = gathered(*array, order);
  }
  for (auto* array : {&radius_m, &mass_kg, &inertia_kg_m2}) *array = gathered(*array, order);
  grain = gathered(grain, order);
  id = gathered(id, order);
}

}  // namespace suffusion::dem
