// The spheres of a DEM system, structure of arrays: what each grain is (radius, mass, moment of
// inertia, coarse or fine, a persistent id) and its state (position, velocity, angular
// velocity) with the force and torque of the current step. SI units. A DemSystem reorders its
// spheres (spatial sorting, removal of sieved grains): an index names a sphere only within
// one state, the id names it for the whole run.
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
  // Forces from outside the DEM (the fluid of the CFD-DEM coupling), added at each force
  // evaluation until changed; zero by default.
  std::vector<Eigen::Vector3d> external_force_N;
  std::vector<double> radius_m;
  std::vector<double> mass_kg;
  std::vector<double> inertia_kg_m2;  // 2/5 m r^2
  std::vector<Grain> grain;
  std::vector<std::size_t> id;  // the index add() gave the sphere; kept through reordering

  std::size_t size() const { return radius_m.size(); }
  // A sphere of `radius_m` and `density_kg_m3` at rest at `position`; returns its index.
  std::size_t add(const Eigen::Vector3d& position, double radius_m, double density_kg_m3, Grain grain,
                  const Eigen::Vector3d& velocity = Eigen::Vector3d::Zero());
  // Keeps the spheres `order` names, in that order: sphere k becomes the old sphere order[k].
  void reorder(const std::vector<std::size_t>& order);
};

// The elements of `values` that `order` names, in that order.
template <class T>
std::vector<T> gathered(const std::vector<T>& values, const std::vector<std::size_t>& order) {
  std::vector<T> out;
  out.reserve(order.size());
  for (const std::size_t k : order) out.push_back(values[k]);
  return out;
}

}  // namespace suffusion::dem
