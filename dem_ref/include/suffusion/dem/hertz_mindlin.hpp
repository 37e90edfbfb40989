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
// The Coulomb cap and the rolling limit use |F_n|. Signs: n points from the partner to this body; the
// forces and torque returned act on this body; the partner gets the opposite force.
#pragma once

#include <Eigen/Core>

#include "suffusion/dem/material.hpp"

namespace suffusion::dem {

// What a contact remembers between steps.
struct ContactHistory {
  Eigen::Vector3d tangential_displacement_m = Eigen::Vector3d::Zero();  // xi
  Eigen::Vector3d rolling_torque_Nm = Eigen::Vector3d::Zero();          // M (the spring's)
};

// The relative motion at a contact: this body minus the partner.
struct ContactKinematics {
  Eigen::Vector3d normal;            // unit, from the partner to this body
  double overlap_m;                  // delta > 0
  Eigen::Vector3d velocity_m_s;      // relative velocity of the contact points
  Eigen::Vector3d rolling_rate_rad_s;  // relative angular velocity (omega_this - omega_partner)
};

struct ContactForce {
  Eigen::Vector3d force_N;          // on this body: normal + tangential
  double normal_force_N;            // F_n, along the normal (push > 0)
  Eigen::Vector3d tangential_force_N;
  Eigen::Vector3d rolling_torque_Nm;  // on this body
  bool sliding;                     // Coulomb cap active
};

ContactForce hertz_mindlin(const PairConstants& pair, const ContactKinematics& contact, double dt_s,
                           ContactHistory& history);

}  // namespace suffusion::dem
