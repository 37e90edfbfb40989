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

}  // namespace

ErosionElementSystem erosion_element(const NodeCoordinates& x_m, const ErosionMaterial& m,
                                     const ErosionVector& now, const ErosionVector& old, double dt,
                                     const ErosionPointState& skeleton_start, unsigned outflow_sides) {
  constexpr int U = 0;
  const auto u = now.head<16>(), u_old = old.head<16>();
  const Vector4 p = corner_values(now, pore_pressure), phi_n = corner_values(now, porosity),
                c_n = corner_values(now, concentration);
  const Vector4 phi_old_n = corner_values(old, porosity), c_old_n = corner_values(old, concentration);
  const Eigen::Matrix<double, 8, 1> q_n = flux_values(now);

  ErosionElementSystem out;
  out.residual.setZero();
  out.jacobian.setZero();
  out.magnitude.setZero();
  auto& R = out.residual;
  auto& K = out.jacobian;
  auto& mag = out.magnitude;
  // Row and column indices of the corner fields.
  auto rows = [](int field) {
    std::array<int, 4> r{};
    for (int a = 0; a < 4; ++a) r[static_cast<std::size_t>(a)] = erosion_dof(a, field);
    return r;
  };
  const std::array<int, 4> P = rows(pore_pressure), F = rows(porosity), C = rows(concentration);
  std::array<int, 8> Q{};
  for (int k = 0; k < 8; ++k) Q[static_cast<std::size_t>(k)] = flux_dof(k);

  const std::vector<QuadraturePoint>& points = gauss_square(3);
  for (std::size_t g = 0; g < points.size(); ++g) {
    const PointGeometry geo = point_geometry(x_m, points[g].xi);
    const double w = points[g].weight * geo.det_J;
    const StrainMatrix B = strain_matrix(geo.displacement_gradients);
    const Row16 bv = B.row(0) + B.row(1);
    const Vector4 N = bilinear4(points[g].xi);
    const Gradients4& G = geo.corner_gradients;
    const FluxShape Nq = flux_shape(N);
    // Changes over the step from the nodal changes: differences of O(1) totals would bury the
    // small increments of short steps in round-off.
    const Eigen::Matrix<double, 16, 1> du = u - u_old;
    const double dJ = bv.dot(du), J = 1.0 + bv.dot(u);
    const double dJ_magnitude = bv.cwiseAbs().dot(du.cwiseAbs());
    const double phi = N.dot(phi_n), c = N.dot(c_n), phi_old = N.dot(phi_old_n);
    const double dphi = N.dot(phi_n - phi_old_n);
    const Eigen::Vector2d q = Nq * q_n, grad_p = G * p, grad_c = G * c_n;
    const SkeletonPoint& skeleton = skeleton_start[g];
    const PointState s = point_state(m, J, phi, c, q, skeleton);
    const Eigen::Matrix3d tangent = skeleton.tangent_Pa.topRows<3>();
    const Eigen::Vector3d stress = skeleton.effective_stress_Pa + tangent * (B * du - skeleton.suffusion_strain_increment);
    const double p_w = N.dot(p);
    const Eigen::Vector2d darcy = s.mobility * grad_p;  // -q of Darcy's law
    const Vector4 Gt_grad_p = G.transpose() * grad_p;

    // R1: equilibrium.
    R.segment<16>(U) += w * B.transpose() * (stress - p_w * m_voigt);
    mag.segment<16>(U) += w * B.cwiseAbs().transpose() * (stress.cwiseAbs() + std::abs(p_w) * m_voigt);
    K.block<16, 16>(U, U) += w * B.transpose() * tangent * B;
    const Eigen::Matrix<double, 16, 1> Bm = B.transpose() * m_voigt;
    for (int a = 0; a < 4; ++a) K.block<16, 1>(U, P[a]) -= w * Bm * N[a];

    // R2: mixture volume.
    // (1 - phi) J - (1 - phi_old) J_old and c phi J - (c phi J)_old, term by term. Their scales
    // are the totals, (1 - phi) J and c phi J: an increment below the totals' round-off cannot
    // be resolved, so a Newton test on the increments alone would never end for short steps.
    const double solid_change = (1.0 - phi_old) * dJ - dphi * J;
    const double solid_change_magnitude = (1.0 - phi) * J + (1.0 - phi_old) * (J - dJ);
    // The fluidised fines are lumped in c (node a holds c_a int N_a phi J): the storage term
    // then keeps c from undershooting after sudden changes, which the consistent form does not.
    const double pore_volume = phi * J, pore_change = dphi * J + phi_old * dJ;
    const double pore_volume_old = pore_volume - pore_change;
    const double eroded = dt * s.rate * J, eroded_magnitude = dt * s.rate_magnitude * J;
    const double dispersion = m.fines_dispersion_m2_s + m.dispersivity_m * s.speed;
    const Eigen::Vector2d fines_flux = c * q - dispersion * grad_c;
    // d(D grad c)/dq = alpha_L grad c (q / |q|)^T Nq
    const Eigen::Matrix<double, 2, 8> dispersion_by_q =
        s.speed > 0.0 ? Eigen::Matrix<double, 2, 8>(m.dispersivity_m * grad_c * (q / s.speed).transpose() * Nq)
                      : Eigen::Matrix<double, 2, 8>::Zero();
    const Eigen::Matrix<double, 4, 8> Gt_dispersion_by_q = G.transpose() * dispersion_by_q;
    const Vector4 r2 = N * dJ + dt * G.transpose() * darcy;
    const Vector4 m2 = N * dJ_magnitude + dt * G.cwiseAbs().transpose() * darcy.cwiseAbs();
    const Vector4 r3 = -N * (solid_change + eroded);
    const Vector4 m3 = N * (solid_change_magnitude + eroded_magnitude);
    const Vector4 fines_change = (c_n - c_old_n) * pore_volume + c_old_n * pore_change;
    const Vector4 fines_change_magnitude = c_n.cwiseAbs() * pore_volume + c_old_n.cwiseAbs() * pore_volume_old;
    const Vector4 r4 = N.cwiseProduct(fines_change) - N * eroded - dt * G.transpose() * fines_flux;
    const Vector4 m4 = N.cwiseProduct(fines_change_magnitude) + N * eroded_magnitude +
                       dt * G.cwiseAbs().transpose() * (c * q).cwiseAbs() +
                       dt * dispersion * G.cwiseAbs().transpose() * grad_c.cwiseAbs();
    const Eigen::Matrix<double, 8, 1> r5 = Nq.transpose() * (q + darcy);
    const Eigen::Matrix<double, 8, 1> m5 = Nq.transpose() * (q.cwiseAbs() + darcy.cwiseAbs());
    for (int a = 0; a < 4; ++a) {
      R[P[a]] += w * r2[a];
      mag[P[a]] += w * m2[a];
      R[F[a]] += w * r3[a];
      mag[F[a]] += w * m3[a];
      R[C[a]] += w * r4[a];
      mag[C[a]] += w * m4[a];
    }
    for (int k = 0; k < 8; ++k) {
      R[Q[k]] += w * r5[k];
      mag[Q[k]] += w * m5[k];
    }

    // Slopes of the point quantities: d(.)/d(u) = (.)_J bv, d(.)/d(phi_n) = (.)_phi N^T, ...
    const double eroded_by_J = dt * (s.rate + J * s.rate_by_J);
    const double eroded_by_phi = dt * J * s.rate_by_phi;
    const Eigen::Matrix<double, 1, 8> eroded_by_q = dt * J * s.rate_by_q.transpose() * Nq;
    const Eigen::Matrix<double, 4, 8> Gt_Nq = G.transpose() * Nq;
    for (int a = 0; a < 4; ++a) {
      const double wa = w * N[a];
      // R2
      K.block<1, 16>(P[a], U) += wa * bv + w * dt * Gt_grad_p[a] * s.mobility_by_J * bv;
      for (int b = 0; b < 4; ++b) {
        K(P[a], P[b]) += w * dt * s.mobility * G.col(a).dot(G.col(b));
        K(P[a], F[b]) += w * dt * Gt_grad_p[a] * s.mobility_by_phi * N[b];
        K(P[a], C[b]) += w * dt * Gt_grad_p[a] * s.mobility_by_c * N[b];
      }
      // R3
      K.block<1, 16>(F[a], U) += wa * (-(1.0 - phi) - eroded_by_J) * bv;
      for (int b = 0; b < 4; ++b) K(F[a], F[b]) += wa * (J - eroded_by_phi) * N[b];
      for (int k = 0; k < 8; ++k) K(F[a], Q[k]) -= wa * eroded_by_q[k];
      // R4
      K.block<1, 16>(C[a], U) += wa * (c_n[a] * phi - eroded_by_J) * bv;
      for (int b = 0; b < 4; ++b) {
        K(C[a], F[b]) += wa * (c_n[a] * J - eroded_by_phi) * N[b];
        K(C[a], C[b]) += (a == b ? wa * pore_volume : 0.0) - w * dt * G.col(a).dot(q) * N[b] +
                         w * dt * dispersion * G.col(a).dot(G.col(b));
      }
      for (int k = 0; k < 8; ++k) {
        K(C[a], Q[k]) += -wa * eroded_by_q[k] - w * dt * c * Gt_Nq(a, k) + w * dt * Gt_dispersion_by_q(a, k);
      }
    }
    // R5: rows (corner a, component d) = N_a (q_d + mobility d_d p_w).
    for (int k = 0; k < 8; ++k) {
      const int a = k / 2, d = k % 2;
      const double wa = w * N[a];
      K.block<1, 16>(Q[k], U) += wa * grad_p[d] * s.mobility_by_J * bv;
      for (int b = 0; b < 4; ++b) {
        K(Q[k], Q[2 * b + d]) += wa * N[b];
        K(Q[k], P[b]) += wa * s.mobility * G(d, b);
        K(Q[k], F[b]) += wa * grad_p[d] * s.mobility_by_phi * N[b];
        K(Q[k], C[b]) += wa * grad_p[d] * s.mobility_by_c * N[b];
      }
    }
  }

  // Discharge of fines through the outflow sides: dt int N c max(q . n, 0) ds.
  for (int side = 0; side < 4; ++side) {
    if (!(outflow_sides & (1u << side))) continue;
    for (const auto& [t, weight] : gauss_line(3)) {
      const SidePoint sp = outflow_point(x_m, side, t);
      const FluxShape Nq = flux_shape(sp.N);
      const double c = sp.N.dot(c_n);
      const double qn = (Nq * q_n).dot(sp.normal_ds);
      if (!(qn > 0.0)) continue;
      const Eigen::Matrix<double, 1, 8> qn_by_q = sp.normal_ds.transpose() * Nq;
      for (int a = 0; a < 4; ++a) {
        const double wa = weight * dt * sp.N[a];
        R[C[a]] += wa * c * qn;
        mag[C[a]] += wa * std::abs(c * qn);
        for (int b = 0; b < 4; ++b) K(C[a], C[b]) += wa * qn * sp.N[b];
        for (int k = 0; k < 8; ++k) K(C[a], Q[k]) += wa * c * qn_by_q[k];
      }
    }
  }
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
