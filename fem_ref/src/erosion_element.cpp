#include "suffusion/fem/erosion_element.hpp"

#include <cmath>

#include "suffusion/fem/element_geometry.hpp"

namespace suffusion::fem {

namespace {

using Row16 = Eigen::Matrix<double, 1, 16>;
using FluxShape = Eigen::Matrix<double, 2, 8>;  // q = Nq (q_x0, q_y0, ..., q_x3, q_y3)

// The element's corner values of one field.
Vector4 corner_values(const ErosionVector& v, int field) {
  return {v[erosion_dof(0, field)], v[erosion_dof(1, field)], v[erosion_dof(2, field)], v[erosion_dof(3, field)]};
}

Eigen::Matrix<double, 8, 1> flux_values(const ErosionVector& v) {
  Eigen::Matrix<double, 8, 1> q;
  for (int a = 0; a < 4; ++a) {
    q[2 * a] = v[erosion_dof(a, flux_x)];
    q[2 * a + 1] = v[erosion_dof(a, flux_y)];
  }
  return q;
}

FluxShape flux_shape(const Vector4& N) {
  FluxShape Nq = FluxShape::Zero();
  for (int a = 0; a < 4; ++a) {
    Nq(0, 2 * a) = N[a];
    Nq(1, 2 * a + 1) = N[a];
  }
  return Nq;
}

// Local index of flux dof k of flux_values() order.
int flux_dof(int k) { return erosion_dof(k / 2, flux_x + k % 2); }

// The constitutive state at a point and its slopes with respect to the point's phi, c, J and q.
struct PointState {
  double J, phi, c, f_c;
  double f_c_by_phi, f_c_by_J;
  double mobility, mobility_by_phi, mobility_by_c, mobility_by_J;  // k / (rho_bar g) [m^2/(Pa s)]
  double permeability;
  double speed;          // |q|
  double mean_stress;    // p'
  double rate;           // n_hat
  // The size of the terms n_hat is the difference of: n_hat = A (f_c - f_rhs) with
  // f_c = 1 - stable / solid, so A (1 + stable / solid + f_rhs). Near f_rhs the rate is the
  // small difference of O(A) terms, and Newton's scale must know it.
  double rate_magnitude;
  double rate_by_phi, rate_by_J;
  Eigen::Vector2d rate_by_q;
};

PointState point_state(const ErosionMaterial& m, double J, double phi, double c, const Eigen::Vector2d& q,
                       const SkeletonPoint& skeleton) {
  PointState s{};
  s.J = J;
  s.phi = phi;
  s.c = c;
  const double stable = (1.0 - m.initial_porosity) * (1.0 - m.initial_fines_content);
  const double solid = (1.0 - phi) * J;
  s.f_c = 1.0 - stable / solid;
  s.f_c_by_phi = -stable / (solid * (1.0 - phi));
  s.f_c_by_J = stable / (solid * J);
  const PermeabilitySlopes k =
      permeability_slopes(m.permeability, phi, s.f_c, m.initial_porosity, m.initial_fines_content);
  const double density = c * m.solid_density_kg_m3 + (1.0 - c) * m.fluid_density_kg_m3;
  const double weight = density * m.gravity_m_s2;
  s.permeability = k.permeability_m_s;
  s.mobility = k.permeability_m_s / weight;
  s.mobility_by_phi = (k.by_porosity + k.by_fines_content * s.f_c_by_phi) / weight;
  s.mobility_by_J = k.by_fines_content * s.f_c_by_J / weight;
  s.mobility_by_c = -s.mobility * (m.solid_density_kg_m3 - m.fluid_density_kg_m3) / density;
  s.speed = q.norm();
  s.mean_stress = skeleton.mean_stress_Pa - skeleton.bulk_modulus_Pa * (J - skeleton.volume_ratio);
  const bool floored = s.mean_stress < m.minimum_mean_stress_Pa;
  const ResidualFinesInputs in{s.speed, floored ? m.minimum_mean_stress_Pa : s.mean_stress, s.f_c,
                               m.initial_fines_content};
  s.rate = volume_exchange_rate(m.erosion, in);
  const ResidualFinesRateDerivatives d = volume_exchange_rate_derivatives(m.erosion, in);
  s.rate_magnitude = d.fines_content * (1.0 + stable / solid + m.erosion.residual_fines_content);
  const double by_stress = floored ? 0.0 : d.mean_stress;
  s.rate_by_phi = d.fines_content * s.f_c_by_phi;
  s.rate_by_J = -by_stress * skeleton.bulk_modulus_Pa + d.fines_content * s.f_c_by_J;
  s.rate_by_q = s.speed > 0.0 ? Eigen::Vector2d(d.seepage_velocity * q / s.speed) : Eigen::Vector2d::Zero();
  return s;
}

// The reference point on side s at the side's parameter t in [-1, 1], running from corner s
// to corner s + 1, and d xi / dt.
void side_point(int side, double t, Eigen::Vector2d& xi, Eigen::Vector2d& dxi_dt) {
  switch (side) {
    case 0: xi = {t, -1.0}; dxi_dt = {1.0, 0.0}; break;
    case 1: xi = {1.0, t}; dxi_dt = {0.0, 1.0}; break;
    case 2: xi = {-t, 1.0}; dxi_dt = {-1.0, 0.0}; break;
    default: xi = {-1.0, -t}; dxi_dt = {0.0, -1.0}; break;
  }
}

// Along an outflow side at parameter t: the corner functions and the outward normal times
// ds / dt (counter-clockwise elements have their interior on the left of each side).
struct SidePoint {
  Vector4 N;
  Eigen::Vector2d normal_ds;
};

SidePoint outflow_point(const NodeCoordinates& x_m, int side, double t) {
  Eigen::Vector2d xi, dxi_dt;
  side_point(side, t, xi, dxi_dt);
  const Eigen::Vector2d tangent = x_m * (serendipity8_gradients(xi).transpose() * dxi_dt);
  return {bilinear4(xi), {tangent.y(), -tangent.x()}};
}

// The rows (and columns) of the corner fields in the element system.
struct CornerRows {
  std::array<int, 4> P, F, C;  // p_w, phi, c
  std::array<int, 8> Q;        // q in flux_values() order
};

const CornerRows& corner_rows() {
  static const CornerRows rows = [] {
    CornerRows r{};
    for (int a = 0; a < 4; ++a) {
      const auto k = static_cast<std::size_t>(a);
      r.P[k] = erosion_dof(a, pore_pressure);
      r.F[k] = erosion_dof(a, porosity);
      r.C[k] = erosion_dof(a, concentration);
    }
    for (int k = 0; k < 8; ++k) r.Q[static_cast<std::size_t>(k)] = flux_dof(k);
    return r;
  }();
  return rows;
}

constexpr int U = 0;  // first displacement row

// The element's corner values at the end and the start of the step.
struct CornerValues {
  Vector4 p, phi_n, c_n, phi_old_n, c_old_n;
  Eigen::Matrix<double, 8, 1> q_n;
};

CornerValues corner_values(const ErosionVector& now, const ErosionVector& old) {
  return {corner_values(now, pore_pressure), corner_values(now, porosity),  corner_values(now, concentration),
          corner_values(old, porosity),      corner_values(old, concentration), flux_values(now)};
}

// What the balances share at a Gauss point: the geometry, the fields and their changes over
// the step, the constitutive state and the erosion term dt n_hat J with its slopes.
struct GaussPoint {
  double w;  // weight det J
  StrainMatrix B;
  Row16 bv;  // d J / d u
  Vector4 N;
  Gradients4 G;
  FluxShape Nq;
  Eigen::Matrix<double, 16, 1> du;
  double dJ, J, dJ_magnitude;
  double phi, c, phi_old, dphi;
  Eigen::Vector2d q, grad_p, grad_c;
  PointState s;
  Eigen::Matrix3d tangent;
  Eigen::Vector3d stress;
  double p_w;
  Eigen::Vector2d darcy;  // -q of Darcy's law
  Vector4 Gt_grad_p;
  double eroded, eroded_magnitude;  // dt n_hat J
  double eroded_by_J, eroded_by_phi;
  Eigen::Matrix<double, 1, 8> eroded_by_q;
};

GaussPoint gauss_point(const NodeCoordinates& x_m, const ErosionMaterial& m, const ErosionVector& now,
                       const ErosionVector& old, const CornerValues& v, double dt, const QuadraturePoint& point,
                       const SkeletonPoint& skeleton) {
  GaussPoint gp;
  const auto u = now.head<16>(), u_old = old.head<16>();
  const PointGeometry geo = point_geometry(x_m, point.xi);
  gp.w = point.weight * geo.det_J;
  gp.B = strain_matrix(geo.displacement_gradients);
  gp.bv = gp.B.row(0) + gp.B.row(1);
  gp.N = bilinear4(point.xi);
  gp.G = geo.corner_gradients;
  gp.Nq = flux_shape(gp.N);
  // Changes over the step from the nodal changes: differences of O(1) totals would bury the
  // small increments of short steps in round-off.
  gp.du = u - u_old;
  gp.dJ = gp.bv.dot(gp.du);
  gp.J = 1.0 + gp.bv.dot(u);
  gp.dJ_magnitude = gp.bv.cwiseAbs().dot(gp.du.cwiseAbs());
  gp.phi = gp.N.dot(v.phi_n);
  gp.c = gp.N.dot(v.c_n);
  gp.phi_old = gp.N.dot(v.phi_old_n);
  gp.dphi = gp.N.dot(v.phi_n - v.phi_old_n);
  gp.q = gp.Nq * v.q_n;
  gp.grad_p = gp.G * v.p;
  gp.grad_c = gp.G * v.c_n;
  gp.s = point_state(m, gp.J, gp.phi, gp.c, gp.q, skeleton);
  gp.tangent = skeleton.tangent_Pa.topRows<3>();
  gp.stress = skeleton.effective_stress_Pa + gp.tangent * (gp.B * gp.du - skeleton.suffusion_strain_increment);
  gp.p_w = gp.N.dot(v.p);
  gp.darcy = gp.s.mobility * gp.grad_p;
  gp.Gt_grad_p = gp.G.transpose() * gp.grad_p;
  gp.eroded = dt * gp.s.rate * gp.J;
  gp.eroded_magnitude = dt * gp.s.rate_magnitude * gp.J;
  // Slopes of the point quantities: d(.)/d(u) = (.)_J bv, d(.)/d(phi_n) = (.)_phi N^T, ...
  gp.eroded_by_J = dt * (gp.s.rate + gp.J * gp.s.rate_by_J);
  gp.eroded_by_phi = dt * gp.J * gp.s.rate_by_phi;
  gp.eroded_by_q = dt * gp.J * gp.s.rate_by_q.transpose() * gp.Nq;
  return gp;
}

// R1, equilibrium (Eq 7.19 of Eq 7.12): int B^T (sigma' - p_w m).
void add_equilibrium(const GaussPoint& gp, ErosionElementSystem& out) {
  const CornerRows& r = corner_rows();
  const double w = gp.w;
  const StrainMatrix& B = gp.B;
  out.residual.segment<16>(U) += w * B.transpose() * (gp.stress - gp.p_w * m_voigt);
  out.magnitude.segment<16>(U) += w * B.cwiseAbs().transpose() * (gp.stress.cwiseAbs() + std::abs(gp.p_w) * m_voigt);
  out.jacobian.block<16, 16>(U, U) += w * B.transpose() * gp.tangent * B;
  const Eigen::Matrix<double, 16, 1> Bm = B.transpose() * m_voigt;
  for (int a = 0; a < 4; ++a) out.jacobian.block<16, 1>(U, r.P[a]) -= w * Bm * gp.N[a];
}

// R2, mixture volume (Eq 7.20 of Eq 7.13): int N (J - J_old) + dt int grad N . (k / (rho_bar g)) grad p_w.
void add_mixture_volume(const GaussPoint& gp, double dt, ErosionElementSystem& out) {
  const CornerRows& r = corner_rows();
  const double w = gp.w;
  const Vector4& N = gp.N;
  const Gradients4& G = gp.G;
  const PointState& s = gp.s;
  auto& K = out.jacobian;
  const Vector4 r2 = N * gp.dJ + dt * G.transpose() * gp.darcy;
  const Vector4 m2 = N * gp.dJ_magnitude + dt * G.cwiseAbs().transpose() * gp.darcy.cwiseAbs();
  for (int a = 0; a < 4; ++a) {
    out.residual[r.P[a]] += w * r2[a];
    out.magnitude[r.P[a]] += w * m2[a];
  }
  for (int a = 0; a < 4; ++a) {
    const double wa = w * N[a];
    K.block<1, 16>(r.P[a], U) += wa * gp.bv + w * dt * gp.Gt_grad_p[a] * s.mobility_by_J * gp.bv;
    for (int b = 0; b < 4; ++b) {
      K(r.P[a], r.P[b]) += w * dt * s.mobility * G.col(a).dot(G.col(b));
      K(r.P[a], r.F[b]) += w * dt * gp.Gt_grad_p[a] * s.mobility_by_phi * N[b];
      K(r.P[a], r.C[b]) += w * dt * gp.Gt_grad_p[a] * s.mobility_by_c * N[b];
    }
  }
}

// R3, skeleton volume (Eq 7.21 of Eq 7.14): int N [(1 - phi_old) J_old - (1 - phi) J - dt n_hat J].
void add_skeleton_volume(const GaussPoint& gp, ErosionElementSystem& out) {
  const CornerRows& r = corner_rows();
  const double w = gp.w, J = gp.J;
  const Vector4& N = gp.N;
  auto& K = out.jacobian;
  // (1 - phi) J - (1 - phi_old) J_old, term by term. Its scale is the total, (1 - phi) J: an
  // increment below the totals' round-off cannot be resolved, so a Newton test on the
  // increments alone would never end for short steps.
  const double solid_change = (1.0 - gp.phi_old) * gp.dJ - gp.dphi * J;
  const double solid_change_magnitude = (1.0 - gp.phi) * J + (1.0 - gp.phi_old) * (J - gp.dJ);
  const Vector4 r3 = -N * (solid_change + gp.eroded);
  const Vector4 m3 = N * (solid_change_magnitude + gp.eroded_magnitude);
  for (int a = 0; a < 4; ++a) {
    out.residual[r.F[a]] += w * r3[a];
    out.magnitude[r.F[a]] += w * m3[a];
  }
  for (int a = 0; a < 4; ++a) {
    const double wa = w * N[a];
    K.block<1, 16>(r.F[a], U) += wa * (-(1.0 - gp.phi) - gp.eroded_by_J) * gp.bv;
    for (int b = 0; b < 4; ++b) K(r.F[a], r.F[b]) += wa * (J - gp.eroded_by_phi) * N[b];
    for (int k = 0; k < 8; ++k) K(r.F[a], r.Q[k]) -= wa * gp.eroded_by_q[k];
  }
}

// R4, fluidised fines (Eq 7.22 of Eq 7.15), in the element: the lumped storage
// (c_a - c_a,old) int N_a phi J + c_a,old int N_a (phi J - (phi J)_old), less the eroded
// dt int N_a n_hat J, less the transport dt int grad N_a . (c q - D grad c).
void add_fluidised_fines(const GaussPoint& gp, const CornerValues& v, const ErosionMaterial& m, double dt,
                         ErosionElementSystem& out) {
  const CornerRows& r = corner_rows();
  const double w = gp.w, J = gp.J, c = gp.c;
  const Vector4& N = gp.N;
  const Gradients4& G = gp.G;
  const Eigen::Vector2d& q = gp.q;
  auto& K = out.jacobian;
  // c phi J - (c phi J)_old, term by term, scaled by the total as R3's change. The fluidised
  // fines are lumped in c (node a holds c_a int N_a phi J): the storage term then keeps c from
  // undershooting after sudden changes, which the consistent form does not.
  const double pore_volume = gp.phi * J, pore_change = gp.dphi * J + gp.phi_old * gp.dJ;
  const double pore_volume_old = pore_volume - pore_change;
  const double dispersion = m.fines_dispersion_m2_s + m.dispersivity_m * gp.s.speed;
  const Eigen::Vector2d fines_flux = c * q - dispersion * gp.grad_c;
  // d(D grad c)/dq = alpha_L grad c (q / |q|)^T Nq
  const Eigen::Matrix<double, 2, 8> dispersion_by_q =
      gp.s.speed > 0.0 ? Eigen::Matrix<double, 2, 8>(m.dispersivity_m * gp.grad_c * (q / gp.s.speed).transpose() * gp.Nq)
                       : Eigen::Matrix<double, 2, 8>::Zero();
  const Eigen::Matrix<double, 4, 8> Gt_dispersion_by_q = G.transpose() * dispersion_by_q;
  const Vector4 fines_change = (v.c_n - v.c_old_n) * pore_volume + v.c_old_n * pore_change;
  const Vector4 fines_change_magnitude = v.c_n.cwiseAbs() * pore_volume + v.c_old_n.cwiseAbs() * pore_volume_old;
  const Vector4 r4 = N.cwiseProduct(fines_change) - N * gp.eroded - dt * G.transpose() * fines_flux;
  const Vector4 m4 = N.cwiseProduct(fines_change_magnitude) + N * gp.eroded_magnitude +
                     dt * G.cwiseAbs().transpose() * (c * q).cwiseAbs() +
                     dt * dispersion * G.cwiseAbs().transpose() * gp.grad_c.cwiseAbs();
  for (int a = 0; a < 4; ++a) {
    out.residual[r.C[a]] += w * r4[a];
    out.magnitude[r.C[a]] += w * m4[a];
  }
  const Eigen::Matrix<double, 4, 8> Gt_Nq = G.transpose() * gp.Nq;
  for (int a = 0; a < 4; ++a) {
    const double wa = w * N[a];
    K.block<1, 16>(r.C[a], U) += wa * (v.c_n[a] * gp.phi - gp.eroded_by_J) * gp.bv;
    for (int b = 0; b < 4; ++b) {
      K(r.C[a], r.F[b]) += wa * (v.c_n[a] * J - gp.eroded_by_phi) * N[b];
      K(r.C[a], r.C[b]) += (a == b ? wa * pore_volume : 0.0) - w * dt * G.col(a).dot(q) * N[b] +
                           w * dt * dispersion * G.col(a).dot(G.col(b));
    }
    for (int k = 0; k < 8; ++k) {
      K(r.C[a], r.Q[k]) += -wa * gp.eroded_by_q[k] - w * dt * c * Gt_Nq(a, k) + w * dt * Gt_dispersion_by_q(a, k);
    }
  }
}

// R4 on the outflow sides (Eq 7.22's boundary term): the fines discharged,
// dt int_outflow N c max(q . n, 0) ds.
void add_fines_discharge(const NodeCoordinates& x_m, const CornerValues& v, double dt, unsigned outflow_sides,
                         ErosionElementSystem& out) {
  const CornerRows& r = corner_rows();
  for (int side = 0; side < 4; ++side) {
    if (!(outflow_sides & (1u << side))) continue;
    for (const auto& [t, weight] : gauss_line(3)) {
      const SidePoint sp = outflow_point(x_m, side, t);
      const FluxShape Nq = flux_shape(sp.N);
      const double c = sp.N.dot(v.c_n);
      const double qn = (Nq * v.q_n).dot(sp.normal_ds);
      if (!(qn > 0.0)) continue;
      const Eigen::Matrix<double, 1, 8> qn_by_q = sp.normal_ds.transpose() * Nq;
      for (int a = 0; a < 4; ++a) {
        const double wa = weight * dt * sp.N[a];
        out.residual[r.C[a]] += wa * c * qn;
        out.magnitude[r.C[a]] += wa * std::abs(c * qn);
        for (int b = 0; b < 4; ++b) out.jacobian(r.C[a], r.C[b]) += wa * qn * sp.N[b];
        for (int k = 0; k < 8; ++k) out.jacobian(r.C[a], r.Q[k]) += wa * c * qn_by_q[k];
      }
    }
  }
}

// R5, Darcy flux (Eq 7.23 of Eq 7.16): int N (q + (k / (rho_bar g)) grad p_w); rows (corner a,
// component d) = N_a (q_d + mobility d_d p_w).
void add_darcy_flux(const GaussPoint& gp, ErosionElementSystem& out) {
  const CornerRows& r = corner_rows();
  const double w = gp.w;
  const Vector4& N = gp.N;
  const PointState& s = gp.s;
  auto& K = out.jacobian;
  const Eigen::Matrix<double, 8, 1> r5 = gp.Nq.transpose() * (gp.q + gp.darcy);
  const Eigen::Matrix<double, 8, 1> m5 = gp.Nq.transpose() * (gp.q.cwiseAbs() + gp.darcy.cwiseAbs());
  for (int k = 0; k < 8; ++k) {
    out.residual[r.Q[k]] += w * r5[k];
    out.magnitude[r.Q[k]] += w * m5[k];
  }
  for (int k = 0; k < 8; ++k) {
    const int a = k / 2, d = k % 2;
    const double wa = w * N[a];
    K.block<1, 16>(r.Q[k], U) += wa * gp.grad_p[d] * s.mobility_by_J * gp.bv;
    for (int b = 0; b < 4; ++b) {
      K(r.Q[k], r.Q[2 * b + d]) += wa * N[b];
      K(r.Q[k], r.P[b]) += wa * s.mobility * gp.G(d, b);
      K(r.Q[k], r.F[b]) += wa * gp.grad_p[d] * s.mobility_by_phi * N[b];
      K(r.Q[k], r.C[b]) += wa * gp.grad_p[d] * s.mobility_by_c * N[b];
    }
  }
}

}  // namespace

ErosionElementSystem erosion_element(const NodeCoordinates& x_m, const ErosionMaterial& m,
                                     const ErosionVector& now, const ErosionVector& old, double dt,
                                     const ErosionPointState& skeleton_start, unsigned outflow_sides) {
  const CornerValues v = corner_values(now, old);
  ErosionElementSystem out;
  out.residual.setZero();
  out.jacobian.setZero();
  out.magnitude.setZero();
  const std::vector<QuadraturePoint>& points = gauss_square(3);
  for (std::size_t g = 0; g < points.size(); ++g) {
    const GaussPoint gp = gauss_point(x_m, m, now, old, v, dt, points[g], skeleton_start[g]);
    add_equilibrium(gp, out);
    add_mixture_volume(gp, dt, out);
    add_skeleton_volume(gp, out);
    add_fluidised_fines(gp, v, m, dt, out);
    add_darcy_flux(gp, out);
  }
  add_fines_discharge(x_m, v, dt, outflow_sides, out);
  return out;
}

Eigen::Vector3d erosion_point_strain_increment(const NodeCoordinates& x_m, const ErosionVector& now,
                                               const ErosionVector& old, int g) {
  const PointGeometry geo = point_geometry(x_m, gauss_square(3)[static_cast<std::size_t>(g)].xi);
  return strain_matrix(geo.displacement_gradients) * (now.head<16>() - old.head<16>());
}

PointStressState erosion_point_stress(const Eigen::Vector3d& strain_increment, const SkeletonPoint& start) {
  const Eigen::Vector4d change = start.tangent_Pa * (strain_increment - start.suffusion_strain_increment);
  return {start.effective_stress_Pa + change.head<3>(), start.out_of_plane_stress_Pa + change[3]};
}

double equivalent_shear_strain(const Eigen::Vector3d& e, double e_zz) {
  const double mean = (e[0] + e[1] + e_zz) / 3.0;
  const double dxx = e[0] - mean, dyy = e[1] - mean, dzz = e_zz - mean, half_shear = 0.5 * e[2];
  return std::sqrt(2.0 / 3.0 * (dxx * dxx + dyy * dyy + dzz * dzz + 2.0 * half_shear * half_shear));
}

double plastic_shear_increment(const Eigen::Vector3d& strain, const PointStressState& ds, const SkeletonPoint& start) {
  const double mean = (ds.in_plane_Pa[0] + ds.in_plane_Pa[1] + ds.out_of_plane_Pa) / 3.0;
  const double volumetric = mean / (3.0 * start.elastic_bulk_Pa);  // per normal component
  const double two_g = 2.0 * start.elastic_shear_Pa;
  const Eigen::Vector3d elastic((ds.in_plane_Pa[0] - mean) / two_g + volumetric,
                                (ds.in_plane_Pa[1] - mean) / two_g + volumetric, ds.in_plane_Pa[2] / start.elastic_shear_Pa);
  const double elastic_zz = (ds.out_of_plane_Pa - mean) / two_g + volumetric;
  return equivalent_shear_strain(strain - elastic, -elastic_zz);
}

SkeletonTangent elastic_tangent(const LinearElasticity& skeleton) {
  SkeletonTangent C;
  C.topRows<3>() = skeleton.plane_strain_stiffness_Pa();
  C.row(3) = skeleton.poisson_ratio * (C.row(0) + C.row(1));
  return C;
}

double tangent_bulk_modulus(const SkeletonTangent& C) {
  return (C(0, 0) + C(0, 1) + C(1, 0) + C(1, 1) + C(3, 0) + C(3, 1)) / 6.0;
}

SkeletonPoint elastic_point(const LinearElasticity& skeleton) {
  SkeletonPoint p;
  p.tangent_Pa = elastic_tangent(skeleton);
  p.bulk_modulus_Pa = tangent_bulk_modulus(p.tangent_Pa);
  p.elastic_bulk_Pa = skeleton.bulk_modulus_Pa();
  p.elastic_shear_Pa = skeleton.shear_modulus_Pa();
  return p;
}

ErosionPointFields erosion_point_fields(const NodeCoordinates& x_m, const ErosionMaterial& m,
                                        const ErosionVector& now, const Eigen::Vector2d& xi,
                                        const SkeletonPoint& skeleton) {
  const PointGeometry geo = point_geometry(x_m, xi);
  const StrainMatrix B = strain_matrix(geo.displacement_gradients);
  const Vector4 N = bilinear4(xi);
  const double J = 1.0 + (B.row(0) + B.row(1)).dot(now.head<16>());
  const Eigen::Vector2d q = flux_shape(N) * flux_values(now);
  const PointState s = point_state(m, J, N.dot(corner_values(now, porosity)), N.dot(corner_values(now, concentration)), q,
                                   skeleton);
  return {J, s.phi, s.c, s.f_c, s.permeability, s.speed, s.mean_stress, s.rate};
}

ElementFines element_fines(const NodeCoordinates& x_m, const ErosionMaterial& m, const ErosionVector& now,
                           unsigned outflow_sides) {
  const double stable = (1.0 - m.initial_porosity) * (1.0 - m.initial_fines_content);
  const Vector4 phi_n = corner_values(now, porosity), c_n = corner_values(now, concentration);
  const Eigen::Matrix<double, 8, 1> q_n = flux_values(now);
  ElementFines fines{0.0, 0.0, 0.0};
  for (const QuadraturePoint& point : gauss_square(3)) {
    const PointGeometry geo = point_geometry(x_m, point.xi);
    const StrainMatrix B = strain_matrix(geo.displacement_gradients);
    const Vector4 N = bilinear4(point.xi);
    const double w = point.weight * geo.det_J;
    const double J = 1.0 + (B.row(0) + B.row(1)).dot(now.head<16>());
    const double phi = N.dot(phi_n);
    fines.attached_m2 += w * ((1.0 - phi) * J - stable);
    fines.fluidised_m2 += w * N.dot(c_n) * phi * J;  // = sum over a of c_a int N_a phi J, R4's storage
  }
  for (int side = 0; side < 4; ++side) {
    if (!(outflow_sides & (1u << side))) continue;
    for (const auto& [t, weight] : gauss_line(3)) {
      const SidePoint sp = outflow_point(x_m, side, t);
      const double qn = (flux_shape(sp.N) * q_n).dot(sp.normal_ds);
      if (qn > 0.0) fines.discharge_m2_s += weight * sp.N.dot(c_n) * qn;
    }
  }
  return fines;
}

}  // namespace suffusion::fem
