// DemSystem::contact_list(): the contacts of the current state for analysis. The geometry is
// that of the force loop (system.cpp): a pair touches when |x_i - x_j| < r_i + r_j, x_i - x_j
// to the nearest periodic image; the pair and wall contacts come from the same helpers
// (contact_kinematics.hpp), with the law on a copy of each history and dt = 0, which projects
// the stored tangential displacement onto the current tangent plane and caps it, without
// advancing it.
#include <cmath>

#include "contact_kinematics.hpp"
#include "suffusion/dem/system.hpp"

namespace suffusion::dem {

ContactList DemSystem::contact_list() const {
  const Particles& p = particles_;
  ContactList out;
  out.spheres.reserve(contacts_);
  for (std::size_t i = 0; i < p.size(); ++i) {
    for (std::size_t k = neighbors_.begin(i); k < neighbors_.end(i); ++k) {
      const std::size_t j = neighbors_.partner(k);
      const Eigen::Vector3d d = settings_.periodic.any() ? settings_.periodic.separation(p.position_m[i], p.position_m[j])
                                                         : Eigen::Vector3d(p.position_m[i] - p.position_m[j]);
      const double touch = p.radius_m[i] + p.radius_m[j];
      const double squared = d.squaredNorm();
      if (squared >= touch * touch) continue;
      LawHistory<double> history{vec3(neighbors_.history(k).tangential_displacement_m),
                                 vec3(neighbors_.history(k).rolling_torque_Nm)};
      const detail::PairContact<double> contact =
          detail::sphere_pair_contact(sphere_pair_, detail::pair_input(p, i, j, d, squared), 0.0, history);
      SphereContact c;
      c.i = i;
      c.j = j;
      c.overlap_m = contact.overlap_m;
      c.normal = eigen(contact.normal);
      c.branch_m = d;
      c.normal_force_N = contact.law.normal_force_N;
      c.tangential_force_N = eigen(contact.law.tangential_force_N);
      out.spheres.push_back(c);
    }
  }
  for (std::size_t w = 0; w < walls_.size(); ++w) {
    const PlaneWall& wall = walls_[w];
    for (std::size_t i = 0; i < p.size(); ++i) {
      const std::optional<detail::WallTouch> touch = detail::wall_touch(wall, p, i);
      if (!touch) continue;
      const PairConstants pair = wall_constants(wall_pair_, p.radius_m[i], p.mass_kg[i]);
      ContactHistory history = wall_history_[w][i];
      const ContactForce f = hertz_mindlin(pair, detail::wall_kinematics(wall, p, i, *touch), 0.0, history);
      WallContact c;
      c.sphere = i;
      c.wall = w;
      c.normal = touch->normal;
      c.branch_m = touch->arm_m * touch->normal;
      c.point_m = p.position_m[i] - c.branch_m;
      c.overlap_m = touch->overlap_m;
      c.normal_force_N = f.normal_force_N;
      c.force_N = f.force_N;
      out.walls.push_back(c);
    }
  }
  return out;
}

}  // namespace suffusion::dem
