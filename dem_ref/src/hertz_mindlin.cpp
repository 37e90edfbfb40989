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

  // Tangential history: turned into the current tangent plane, keeping its length.
  Eigen::Vector3d& xi = h.tangential_displacement_m;
  const double length = xi.norm();
  xi -= xi.dot(n) * n;
  const double projected = xi.norm();
  if (projected > 0.0) xi *= length / projected;
  xi += v_t * dt;
  Eigen::Vector3d f_t = -s_t * xi - gamma_t * v_t;
  const double cap = p.friction * std::fabs(out.normal_force_N);
  const double magnitude = f_t.norm();
  out.sliding = magnitude > cap;
  if (out.sliding) {
    const double scale = magnitude > 0.0 ? cap / magnitude : 0.0;
    // The history that gives |F_t| = mu F_n with the same damping (LIGGGHTS' cut-back).
    xi = scale * (xi + gamma_t / s_t * v_t) - gamma_t / s_t * v_t;
    f_t *= scale;
  }
  out.tangential_force_N = f_t;
  out.force_N = out.normal_force_N * n + f_t;

  // Rolling: a spring on the rolling part of the relative rotation, capped.
  Eigen::Vector3d& m_r = h.rolling_torque_Nm;
  if (p.rolling_friction > 0.0) {
    const Eigen::Vector3d rolling = c.rolling_rate_rad_s - c.rolling_rate_rad_s.dot(n) * n;
    const double k_r = 2.25 * k_n * p.rolling_friction * p.rolling_friction * p.effective_radius_m *
                       p.effective_radius_m;
    m_r -= m_r.dot(n) * n;
    m_r -= k_r * dt * rolling;
    const double limit = p.rolling_friction * p.effective_radius_m * std::fabs(out.normal_force_N);
    const double size = m_r.norm();
    if (size > limit) m_r *= limit / size;
  }
  out.rolling_torque_Nm = m_r;
  return out;
}

}  // namespace suffusion::dem
