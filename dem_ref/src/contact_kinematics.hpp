// Internal to dem_ref: the geometry and relative motion of a contact, shared by the force loop
// (system.cpp) and the contact enumeration (contact_list.cpp), so that both evaluate a contact
// the same way.
#pragma once

#include <Eigen/Geometry>
#include <optional>

#include "suffusion/dem/hertz_mindlin.hpp"
#include "suffusion/dem/particles.hpp"
#include "suffusion/dem/walls.hpp"

namespace suffusion::dem::detail {

// The unit normal d / |d| from the partner to this body (one division, then products).
[[gnu::always_inline]] inline Eigen::Vector3d unit_normal(const Eigen::Vector3d& d, double distance) {
  return (1.0 / distance) * d;
}

// The relative motion of sphere i against a partner j at contact normal n (from j to i), with
// the contact radii c = R - delta/2 of LIGGGHTS. Inlined into the force loop.
[[gnu::always_inline]] inline ContactKinematics kinematics(const Particles& p, std::size_t i, std::size_t j,
                                                          const Eigen::Vector3d& n, double overlap) {
  const Eigen::Vector3d spin = (p.radius_m[i] - 0.5 * overlap) * p.angular_velocity_rad_s[i] +
                               (p.radius_m[j] - 0.5 * overlap) * p.angular_velocity_rad_s[j];
  return {n, overlap, p.velocity_m_s[i] - p.velocity_m_s[j] - spin.cross(n),
          p.angular_velocity_rad_s[i] - p.angular_velocity_rad_s[j]};
}

// Where sphere i touches a wall: the normal (from the wall to the sphere), the overlap and the
// lever arm R - delta from the centre to the contact point on the wall.
struct WallTouch {
  Eigen::Vector3d normal;
  double overlap_m;
  double arm_m;
};

// The contact of sphere i with the plane, or with the solid part of a sieve or plate nearest
// its centre; none when they do not touch (or the centre is behind an infinite plain wall).
inline std::optional<WallTouch> wall_touch(const PlaneWall& wall, const Particles& p,
                                           std::size_t i) {
  const double height = wall.distance(p.position_m[i]);
  const bool nearest_point = wall.touched_at_nearest_point();
  if (height >= p.radius_m[i] || (!nearest_point && height <= 0.0)) return std::nullopt;
  if (!nearest_point) {
    const double overlap = p.radius_m[i] - height;
    return WallTouch{wall.normal, overlap, p.radius_m[i] - overlap};
  }
  const Eigen::Vector3d gap = p.position_m[i] - wall.nearest_solid_point(p.position_m[i]);
  const double distance = gap.norm();
  const double overlap = p.radius_m[i] - distance;
  if (overlap <= 0.0 || distance == 0.0) return std::nullopt;
  return WallTouch{gap / distance, overlap, p.radius_m[i] - overlap};
}

// The wall is a body of infinite radius and mass moving with its velocity and not turning;
// the sphere's contact point is the arm R - delta from its centre.
inline ContactKinematics wall_kinematics(const PlaneWall& wall, const Particles& p, std::size_t i,
                                         const WallTouch& touch) {
  return {touch.normal, touch.overlap_m,
          p.velocity_m_s[i] - wall.velocity_m_s -
              (touch.arm_m * p.angular_velocity_rad_s[i]).cross(touch.normal),
          p.angular_velocity_rad_s[i]};
}

}  // namespace suffusion::dem::detail
