// Internal to dem_ref: the geometry and relative motion of a contact, shared by the force loop
// (system.cpp) and the contact enumeration (contact_list.cpp), so that both evaluate a contact
// the same way.
#pragma once

#include <Eigen/Geometry>
#include <optional>

#include "suffusion/dem/hertz_mindlin.hpp"
#include "suffusion/dem/lanes.hpp"
#include "suffusion/dem/material.hpp"
#include "suffusion/dem/particles.hpp"
#include "suffusion/dem/vec3.hpp"
#include "suffusion/dem/walls.hpp"

namespace suffusion::dem::detail {

// What the force loop reads for a touching sphere pair (i, j): x_i - x_j (to the nearest
// image), its squared length, and both spheres' radii, masses and motion. On double one pair,
// on Lanes<W> W (pair_input).
template <class T>
struct PairInput {
  Vec3<T> separation_m;
  T squared_distance_m2;
  T radius_i_m, radius_j_m, mass_i_kg, mass_j_kg;
  Vec3<T> velocity_i_m_s, velocity_j_m_s, spin_i_rad_s, spin_j_rad_s;
};

// A touching pair's geometry, the law's forces on i and both spheres' torques.
template <class T>
struct PairContact {
  T overlap_m;
  Vec3<T> normal;  // unit, from j to i
  LawForce<T> law;
  Vec3<T> torque_i_Nm, torque_j_Nm;
};

inline PairInput<double> pair_input(const Particles& p, std::size_t i, std::size_t j, const Eigen::Vector3d& d,
                                    double squared) {
  return {vec3(d),
          squared,
          p.radius_m[i],
          p.radius_m[j],
          p.mass_kg[i],
          p.mass_kg[j],
          vec3(p.velocity_m_s[i]),
          vec3(p.velocity_m_s[j]),
          vec3(p.angular_velocity_rad_s[i]),
          vec3(p.angular_velocity_rad_s[j])};
}

// W pairs, (i[l], j[l]) with separations d[l], in the lanes.
template <int W>
[[gnu::always_inline]] inline PairInput<Lanes<W>> pair_input(const Particles& p, const std::size_t (&i)[W], const std::size_t (&j)[W],
                                      const Eigen::Vector3d (&d)[W], const double (&squared)[W]) {
  const auto scalars = [](const auto& value) {
    Lanes<W> out;
    for (int l = 0; l < W; ++l) out.v[l] = value(l);
    return out;
  };
  return {lanes_of<W>([&](int l) -> const Eigen::Vector3d& { return d[l]; }),
          scalars([&](int l) { return squared[l]; }),
          scalars([&](int l) { return p.radius_m[i[l]]; }),
          scalars([&](int l) { return p.radius_m[j[l]]; }),
          scalars([&](int l) { return p.mass_kg[i[l]]; }),
          scalars([&](int l) { return p.mass_kg[j[l]]; }),
          lanes_of<W>([&](int l) -> const Eigen::Vector3d& { return p.velocity_m_s[i[l]]; }),
          lanes_of<W>([&](int l) -> const Eigen::Vector3d& { return p.velocity_m_s[j[l]]; }),
          lanes_of<W>([&](int l) -> const Eigen::Vector3d& { return p.angular_velocity_rad_s[i[l]]; }),
          lanes_of<W>([&](int l) -> const Eigen::Vector3d& { return p.angular_velocity_rad_s[j[l]]; })};
}

// The contact of a touching pair: the normal as d times one reciprocal; R* and m* in series
// (as pair_constants); the relative velocity of the contact points with the contact radii
// c = R - delta/2 of LIGGGHTS; the law; the torques -c n x F_t -+ M. Inlined into the force
// loop.
template <class T>
[[gnu::always_inline]] inline PairContact<T> sphere_pair_contact(const MaterialPair& m, const PairInput<T>& in,
                                                                 double dt, LawHistory<T>& history) {
  const T distance = sqrt(in.squared_distance_m2);
  PairContact<T> c;
  c.overlap_m = (in.radius_i_m + in.radius_j_m) - distance;
  c.normal = (T(1.0) / distance) * in.separation_m;
  const T arm_i = in.radius_i_m - T(0.5) * c.overlap_m;
  const T arm_j = in.radius_j_m - T(0.5) * c.overlap_m;
  const Vec3<T> spin = arm_i * in.spin_i_rad_s + arm_j * in.spin_j_rad_s;
  const LawKinematics<T> kinematics{c.normal, c.overlap_m,
                                    (in.velocity_i_m_s - in.velocity_j_m_s) - cross(spin, c.normal),
                                    in.spin_i_rad_s - in.spin_j_rad_s};
  c.law = hertz_mindlin_law(m, in_series(in.radius_i_m, in.radius_j_m), in_series(in.mass_i_kg, in.mass_j_kg),
                            kinematics, dt, history);
  const Vec3<T> shear_torque = cross(c.normal, c.law.tangential_force_N);
  c.torque_i_Nm = (-arm_i) * shear_torque + c.law.rolling_torque_Nm;
  c.torque_j_Nm = (-arm_j) * shear_torque - c.law.rolling_torque_Nm;
  return c;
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
