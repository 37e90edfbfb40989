#include "suffusion/dem/hertz_mindlin.hpp"

#include <cmath>

namespace suffusion::dem {

namespace {
const double damping_factor = -2.0 * std::sqrt(5.0 / 6.0);
}

ContactForce hertz_mindlin(const PairConstants& p, const ContactKinematics& c, double dt, ContactHistory& h) {
  const Eigen::Vector3d& n = c.normal;
  const double root = std::sqrt(p.effective_radius_m * c.overlap_m);
  const double s_n = 2.0 * p.effective_modulus_Pa * root;
  const double s_t = 8.0 * p.effective_shear_Pa * root;
  const double k_n = 2.0 / 3.0 * s_n;  // 4/3 E* sqrt(R* delta)
  const double gamma_n = damping_factor * p.damping_ratio * std::sqrt(s_n * p.effective_mass_kg);
  const double gamma_t = damping_factor * p.damping_ratio * std::sqrt(s_t * p.effective_mass_kg);

  const double v_n = c.velocity_m_s.dot(n);
  const Eigen::Vector3d v_t = c.velocity_m_s - v_n * n;
  ContactForce out;
  out.normal_force_N = k_n * c.overlap_m - gamma_n * v_n;

  // Tangential history, projected onto the current tangent plane.
  Eigen::Vector3d& xi = h.tangential_displacement_m;
  xi += v_t * dt;
  xi -= xi.dot(n) * n;
  Eigen::Vector3d f_t = -s_t * xi;
  const double cap = p.friction * std::fabs(out.normal_force_N);
  const double spring = f_t.norm();
  out.sliding = spring > cap;
  if (out.sliding) {
    // Coulomb on the spring part; the history shrinks to what the cap allows, no damping.
    f_t *= cap / spring;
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
    const double size = m_r.norm();
    if (size > limit) m_r *= limit / size;
  }
  out.rolling_torque_Nm = -m_r;
  return out;
}

}  // namespace suffusion::dem
