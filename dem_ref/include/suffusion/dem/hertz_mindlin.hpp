// The contact law, a pure kernel: Hertz-Mindlin with no-slip tangential stiffness, tangential
// elastic displacement history, Coulomb cap and restitution damping, in the form of LIGGGHTS
// `pair gran model hertz tangential history` (v3.8), and the elastic-plastic spring rolling
// resistance of LIGGGHTS `rolling_friction epsd2` (Iwashita & Oda 1998; Ai et al. 2011).
//
// With overlap delta > 0 and S_n = 2 E* sqrt(R* delta), S_t = 8 G* sqrt(R* delta):
//   normal:     F_n = k_n delta - gamma_n v_n,   k_n = 4/3 E* sqrt(R* delta),
//               gamma_n = -2 sqrt(5/6) beta sqrt(S_n m*)       (v_n > 0: separating)
//   tangential: xi += v_t dt, projected onto the tangent plane; k_t = S_t,
//               gamma_t = -2 sqrt(5/6) beta sqrt(S_t m*); if k_t |xi| > mu |F_n| (sliding)
//               F_t = -mu |F_n| xi/|xi| and xi is cut back to -F_t/k_t, else
//               F_t = -k_t xi - gamma_t v_t
//   rolling:    M += k_r omega_roll dt,  k_r = k_t R*^2,  |M| <= mu_r |F_n| R*, torque -M
// (LIGGGHTS 3.8 sources and manual; tests/bench/liggghts/README.md lists the formulas and a
// two-sphere check against LIGGGHTS to 10 digits).
// As in LIGGGHTS by default (`limitForce off`), F_n may pull slightly while the spheres
// separate fast: the damping then acts to the end of the contact, which is what makes the
// restitution equal the input e (capping F_n at 0 raised e = 0.3 to 0.40 in our impact test).
// The Coulomb cap and the rolling limit use |F_n|. Signs: n points from the partner to this body;
// the forces and torque returned act on this body; the partner gets the opposite force.
#pragma once

#include <Eigen/Core>
#include <cmath>

#include "suffusion/dem/lanes.hpp"
#include "suffusion/dem/material.hpp"
#include "suffusion/dem/vec3.hpp"

namespace suffusion::dem {

// What a contact remembers between steps.
struct ContactHistory {
  Eigen::Vector3d tangential_displacement_m = Eigen::Vector3d::Zero();  // xi
  Eigen::Vector3d rolling_torque_Nm = Eigen::Vector3d::Zero();          // M (the spring's)
};

// The relative motion at a contact: this body minus the partner.
struct ContactKinematics {
  Eigen::Vector3d normal;              // unit, from the partner to this body
  double overlap_m;                    // delta > 0
  Eigen::Vector3d velocity_m_s;        // relative velocity of the contact points
  Eigen::Vector3d rolling_rate_rad_s;  // relative angular velocity (omega_this - omega_partner)
};

struct ContactForce {
  Eigen::Vector3d force_N;  // on this body: normal + tangential
  double normal_force_N;    // F_n, along the normal (push > 0)
  Eigen::Vector3d tangential_force_N;
  Eigen::Vector3d rolling_torque_Nm;  // on this body
  bool sliding;                       // Coulomb cap active
};

// The law on a number type T: double for one contact, Lanes<W> for W at once (lanes.hpp);
// each lane of a Lanes evaluation has the bits of the double one. R* and m* are T's, the
// materials' constants are shared by the lanes. Both branches of the caps are evaluated and
// one selected, so that the lanes may differ in which acts.
template <class T>
struct LawKinematics {
  Vec3<T> normal;
  T overlap_m;
  Vec3<T> velocity_m_s;
  Vec3<T> rolling_rate_rad_s;
};
template <class T>
struct LawHistory {
  Vec3<T> tangential_displacement_m, rolling_torque_Nm;
};
template <class T>
struct LawForce {
  Vec3<T> force_N;
  T normal_force_N;
  Vec3<T> tangential_force_N;
  Vec3<T> rolling_torque_Nm;
  decltype(T() > T()) sliding;
};

// Inline: the force loop calls it for every contact of every step.
template <class T>
[[gnu::always_inline]] inline LawForce<T> hertz_mindlin_law(const MaterialPair& p, const T& effective_radius_m,
                                                             const T& effective_mass_kg, const LawKinematics<T>& c,
                                                             double dt, LawHistory<T>& h) {
  const double damping_factor = -2.0 * std::sqrt(5.0 / 6.0);
  const Vec3<T>& n = c.normal;
  const T root = sqrt(effective_radius_m * c.overlap_m);
  const T s_n = T(2.0 * p.effective_modulus_Pa) * root;
  const T s_t = T(8.0 * p.effective_shear_Pa) * root;
  const T k_n = T(2.0 / 3.0) * s_n;  // 4/3 E* sqrt(R* delta)
  const T gamma_n = T(damping_factor * p.damping_ratio) * sqrt(s_n * effective_mass_kg);
  const T gamma_t = T(p.shear_damping_scale) * gamma_n;  // sqrt(S_t m*) = sqrt(S_t / S_n) sqrt(S_n m*)

  const T v_n = dot(c.velocity_m_s, n);
  const Vec3<T> v_t = c.velocity_m_s - v_n * n;
  LawForce<T> out;
  out.normal_force_N = k_n * c.overlap_m - gamma_n * v_n;

  // Tangential history, projected onto the current tangent plane.
  Vec3<T> xi = h.tangential_displacement_m + T(dt) * v_t;
  xi = xi - dot(xi, n) * n;
  const Vec3<T> spring = (-s_t) * xi;
  const T cap = T(p.friction) * abs(out.normal_force_N);
  const T spring_squared = squared_norm(spring);
  out.sliding = spring_squared > cap * cap;
  // Sliding: Coulomb on the spring part, the history cut back to what the cap allows, no
  // damping. Sticking: the spring and its damper.
  const Vec3<T> capped = (cap / sqrt(spring_squared)) * spring;
  out.tangential_force_N = select(out.sliding, capped, spring - gamma_t * v_t);
  h.tangential_displacement_m = select(out.sliding, (-capped) / s_t, xi);
  out.force_N = out.normal_force_N * n + out.tangential_force_N;

  // Rolling (epsd2): a spring k_r = k_t R*^2 on the rolling part of the relative rotation,
  // capped at mu_r |F_n| R*; this body gets -M.
  Vec3<T>& m_r = h.rolling_torque_Nm;
  if (p.rolling_friction > 0.0) {
    const Vec3<T> rolling = c.rolling_rate_rad_s - dot(c.rolling_rate_rad_s, n) * n;
    m_r = m_r + (s_t * effective_radius_m * effective_radius_m * T(dt)) * rolling;
    const T limit = T(p.rolling_friction) * abs(out.normal_force_N) * effective_radius_m;
    const T size_squared = squared_norm(m_r);
    m_r = select(size_squared > limit * limit, (limit / sqrt(size_squared)) * m_r, m_r);
  }
  out.rolling_torque_Nm = -m_r;
  return out;
}

// The normal Hertz spring alone, for what reads it outside the force loop: its elastic energy,
// the integral of 4/3 E* sqrt(R*) delta^(3/2) over delta (the energy budget) ...
inline double hertz_elastic_energy_J(const MaterialPair& m, double effective_radius_m, double overlap_m) {
  return 8.0 / 15.0 * m.effective_modulus_Pa * std::sqrt(effective_radius_m) * std::pow(overlap_m, 2.5);
}

// ... its tangent stiffness dF_n/d delta = S_n = 2 E* sqrt(R* delta) and its elastic force
// 4/3 E* sqrt(R* delta) delta (what a wall's stress servo reads, walls.hpp).
inline double hertz_normal_stiffness_N_m(const MaterialPair& m, double effective_radius_m, double overlap_m) {
  return 2.0 * m.effective_modulus_Pa * std::sqrt(effective_radius_m * overlap_m);
}
inline double hertz_elastic_normal_force_N(const MaterialPair& m, double effective_radius_m, double overlap_m) {
  return 4.0 / 3.0 * m.effective_modulus_Pa * std::sqrt(effective_radius_m * overlap_m) * overlap_m;
}

// The law on one contact, in Eigen's vectors.
inline ContactForce hertz_mindlin(const PairConstants& p, const ContactKinematics& c, double dt,
                                  ContactHistory& h) {
  LawHistory<double> history{vec3(h.tangential_displacement_m), vec3(h.rolling_torque_Nm)};
  const LawForce<double> f = hertz_mindlin_law<double>(
      p, p.effective_radius_m, p.effective_mass_kg,
      {vec3(c.normal), c.overlap_m, vec3(c.velocity_m_s), vec3(c.rolling_rate_rad_s)}, dt, history);
  h = {eigen(history.tangential_displacement_m), eigen(history.rolling_torque_Nm)};
  return {eigen(f.force_N), f.normal_force_N, eigen(f.tangential_force_N), eigen(f.rolling_torque_Nm), f.sliding};
}

}  // namespace suffusion::dem
