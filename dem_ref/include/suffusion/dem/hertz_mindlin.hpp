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

#include "suffusion/dem/material.hpp"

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

// Inline: the force loop calls it for every contact of every step.
[[gnu::always_inline]] inline ContactForce hertz_mindlin(const PairConstants& p,
                                                         const ContactKinematics& c, double dt,
                                                         ContactHistory& h) {
  const double damping_factor = -2.0 * std::sqrt(5.0 / 6.0);
  const Eigen::Vector3d& n = c.normal;
  const double root = std::sqrt(p.effective_radius_m * c.overlap_m);
  const double s_n = 2.0 * p.effective_modulus_Pa * root;
  const double s_t = 8.0 * p.effective_shear_Pa * root;
  const double k_n = 2.0 / 3.0 * s_n;  // 4/3 E* sqrt(R* delta)
  const double gamma_n = damping_factor * p.damping_ratio * std::sqrt(s_n * p.effective_mass_kg);
  const double gamma_t = p.shear_damping_scale * gamma_n;  // sqrt(S_t m*) = sqrt(S_t / S_n) sqrt(S_n m*)

  const double v_n = c.velocity_m_s.dot(n);
  const Eigen::Vector3d v_t = c.velocity_m_s - v_n * n;
  ContactForce out;
  out.normal_force_N = k_n * c.overlap_m - gamma_n * v_n;

  // Tangential history, projected onto the current tangent plane.
  Eigen::Vector3d& xi = h.tangential_displacement_m;
  xi += v_t * dt;
  xi -= xi.dot(n) * n;
  Eigen::Vector3d f_t = -s_t * xi;
  // The square roots only where a cap acts (most contacts stick).
  const double cap = p.friction * std::fabs(out.normal_force_N);
  const double spring_squared = f_t.squaredNorm();
  out.sliding = spring_squared > cap * cap;
  if (out.sliding) {
    // Coulomb on the spring part; the history shrinks to what the cap allows, no damping.
    f_t *= cap / std::sqrt(spring_squared);
    xi = -f_t / s_t;
  } else {
    f_t -= gamma_t * v_t;
  }
  out.tangential_force_N = f_t;
  out.force_N = out.normal_force_N * n + f_t;

  // Rolling (epsd2): a spring k_r = k_t R*^2 on the rolling part of the relative rotation,
  // capped at mu_r |F_n| R*; this body gets -M.
  Eigen::Vector3d& m_r = h.rolling_torque_Nm;
  if (p.rolling_friction > 0.0) {
    const Eigen::Vector3d rolling = c.rolling_rate_rad_s - c.rolling_rate_rad_s.dot(n) * n;
    m_r += s_t * p.effective_radius_m * p.effective_radius_m * dt * rolling;
    const double limit = p.rolling_friction * std::fabs(out.normal_force_N) * p.effective_radius_m;
    const double size_squared = m_r.squaredNorm();
    if (size_squared > limit * limit) m_r *= limit / std::sqrt(size_squared);
  }
  out.rolling_torque_Nm = -m_r;
  return out;
}

}  // namespace suffusion::dem
