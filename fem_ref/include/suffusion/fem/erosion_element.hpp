// The five-field plane-strain element of seepage, erosion and deformation (thesis §7.2-7.3):
// displacement u on the 8-node serendipity functions; pore pressure p_w, porosity phi,
// fluidised-fines concentration c and Darcy flux q on the 4 corner nodes (Eq 7.18).
//
// Signs and units: the FEM's (poroelastic_element.hpp): strain extension positive, stress
// tension positive, p_w the excess pore pressure, compression positive. q is the flux of the
// fluid mixture relative to the skeleton [m/s]; c the volume of fluidised fines per volume of
// fluid mixture [-]; n_hat > 0 erodes (suffusion/predictor/conventions.hpp).
//
// Balance laws, per unit volume of the undeformed body (small strain, J = 1 + eps_v), derived
// from the constituent volume balances rather than copied from Eqs 7.14-7.15, whose exchange
// terms carry the wrong sign for n_hat > 0 (R3/R4 of Eqs 7.21-7.22 have the right one):
//   mixture:          d J / dt + div q = 0                                        (Eq 7.13)
//   skeleton:         d [(1 - phi) J] / dt = -n_hat J                             (Eq 7.14)
//   fluidised fines:  d [c phi J] / dt + div (c q - D grad c) = n_hat J           (Eq 7.15)
//   Darcy:            q = -(k / (rho_bar g)) grad p_w,  rho_bar = c rho_s + (1 - c) rho_f   (7.16, 7.9)
//   stable solid:     (1 - phi)(1 - f_c) J = (1 - phi_0)(1 - f_c0), which gives f_c   (Eq 7.8)
//   equilibrium:      div (sigma' - p_w m) = 0                                    (Eq 7.12)
// k is the hydraulic conductivity of clear water (Eq 6.16 or Eq 7.10); the thesis' kinematic
// viscosity eta_k is held fixed, so that the mixture's mobility falls with its density. Eq 7.8
// as printed, with (1 + eps_v) in the numerator, is the first-order form of 1 / J for a
// compression-positive eps_v; the exact 1 / J is used. D = D_0 + alpha_L |q| [m^2/s] is the
// hydrodynamic dispersion of the suspended fines (not in the thesis; isotropic, with the
// mechanical part of a longitudinal dispersivity alpha_L): without it the pure advection of c
// by Galerkin functions oscillates, and an element Peclet number |q| h / D of at most 2 keeps
// the fines concentration from undershooting (alpha_L >= h / 2). n_hat is the residual-fines law of the predictor (Eq 7.42 with
// f_c - f_rhs) at the local |q|, the mean effective stress p' and f_c.
//
// Residuals (backward Euler; the balance rows are volumes per step, so a step of dt = 0 is the
// undrained response; N are the corner functions), Eqs 7.19-7.23, each with its Jacobian rows
// in a function of erosion_element.cpp named after its balance:
//   R1 = int B^T (sigma'_0 + D_e (eps - eps*) - p_w m)               (external forces by the model)
//   R2 = int N (J - J_old) + dt int grad N . (k / (rho_bar g)) grad p_w
//   R3 = int N [(1 - phi_old) J_old - (1 - phi) J - dt n_hat J]
//   R4_a = (c_a - c_a,old) int N_a phi J + c_a,old int N_a (phi J - (phi J)_old) - dt int N_a n_hat J
//          - dt int grad N_a . (c q - D grad c) + dt int_outflow N_a c max(q . n, 0)
// R4's storage is lumped in c (node a holds c_a int N_a phi J, whose sum over the nodes is
// int c phi J): unlike the consistent form it keeps c from undershooting after sudden changes.
//   R5 = int N (q + (k / (rho_bar g)) grad p_w)
// Summed over all nodes, R3 + R4 state that attached + fluidised + discharged fines are
// conserved exactly by the discrete equations (the test of fines conservation relies on it).
// On sides not marked as outflow the total fines flux is zero (no fines enter with the water).
#pragma once

#include <Eigen/Core>
#include <array>

#include "suffusion/fem/linear_elasticity.hpp"
#include "suffusion/fem/shape_functions.hpp"
#include "suffusion/predictor/erosion_residual_fines.hpp"
#include "suffusion/predictor/permeability.hpp"

namespace suffusion::fem {

struct ErosionMaterial {
  LinearElasticity skeleton;
  PermeabilityParams permeability;          // k of clear water [m/s]
  ResidualFinesErosionParams erosion;       // n_hat, a_e >= 1 (the Jacobian needs d n_hat / d |q|)
  double initial_porosity = 0.375;          // phi_0
  double initial_fines_content = 0.4;       // f_c0
  double solid_density_kg_m3 = 2650.0;      // rho_s
  double fluid_density_kg_m3 = 1000.0;      // rho_f
  double gravity_m_s2 = 9.81;               // g
  double fines_dispersion_m2_s = 0.0;       // D_0 of D = D_0 + alpha_L |q|
  double dispersivity_m = 0.0;              // alpha_L
  // Below this mean effective stress the erosion law sees this value (the law needs p' > 0).
  double minimum_mean_stress_Pa = 1.0e3;
};

// Local unknowns: u_x0, u_y0, ..., u_x7, u_y7 (16), then per corner a = 0..3 the five corner
// fields p_w, phi, c, q_x, q_y (dof 16 + 5 a + field), the order of DofMap(mesh, 5).
inline constexpr int erosion_corner_fields = 5;
enum ErosionField { pore_pressure = 0, porosity = 1, concentration = 2, flux_x = 3, flux_y = 4 };
inline constexpr int erosion_element_dofs = 16 + 4 * erosion_corner_fields;
constexpr int erosion_dof(int corner, int field) { return 16 + erosion_corner_fields * corner + field; }

using ErosionVector = Eigen::Matrix<double, erosion_element_dofs, 1>;
using ErosionMatrix = Eigen::Matrix<double, erosion_element_dofs, erosion_element_dofs>;

// The skeleton at a Gauss point at the start of a step, tension positive, Voigt (xx, yy, xy with
// the engineering shear strain): the effective stress, in plane and out of plane; the tangent
// that turns the step's in-plane strain increment into the stress increment (rows xx, yy, xy,
// zz): linear elasticity, or the critical-state model at the point's state
// (critical_state_skeleton.hpp), along which the stress is carried over the step (forward Euler
// in the stress, so Newton's Jacobian is exact for it); the strain of erosion at constant
// stress applied over the step (thesis Eqs 6.41-6.43; erosion_model.hpp); and what the erosion
// law reads: p' [Pa], compression positive, follows the volume ratio J with the tangent's bulk
// modulus, p' = p'_start - K_t (J - J_start).
//   sigma' = sigma'_start + C (B (u - u_start) - d eps*)
using SkeletonTangent = Eigen::Matrix<double, 4, 3>;
struct SkeletonPoint {
  Eigen::Vector3d effective_stress_Pa = Eigen::Vector3d::Zero();
  double out_of_plane_stress_Pa = 0.0;
  SkeletonTangent tangent_Pa = SkeletonTangent::Zero();
  Eigen::Vector3d suffusion_strain_increment = Eigen::Vector3d::Zero();
  double mean_stress_Pa = 0.0;  // p'_start
  double volume_ratio = 1.0;    // J_start
  double bulk_modulus_Pa = 0.0; // K_t
  // The elastic part of the tangent (linear elasticity's, or Hardin's K and G of Eqs 6.31-6.32
  // at the point's state): what of the step's strain is recoverable (plastic_shear_increment).
  double elastic_bulk_Pa = 0.0;
  double elastic_shear_Pa = 0.0;
};
using ErosionPointState = std::array<SkeletonPoint, 9>;  // gauss_square(3) order

// Linear elasticity as a SkeletonTangent (plane strain: d sigma_zz = nu (d sigma_xx + d sigma_yy)).
SkeletonTangent elastic_tangent(const LinearElasticity& skeleton);
// K_t of a tangent: the change of p' per volumetric strain of an isotropic in-plane strain
// increment, (1/6) sum over rows xx, yy, zz of the columns xx and yy (K for linear elasticity).
double tangent_bulk_modulus(const SkeletonTangent& tangent);
// A point at rest: no stress, the elastic tangent.
SkeletonPoint elastic_point(const LinearElasticity& skeleton);

// The effective stress at the end of the step at Gauss point g of an element.
struct PointStressState {
  Eigen::Vector3d in_plane_Pa;
  double out_of_plane_Pa;
};
// From the step's in-plane strain increment at the point (erosion_point_strain_increment).
PointStressState erosion_point_stress(const Eigen::Vector3d& strain_increment, const SkeletonPoint& start);
// The in-plane strain increment B (u - u_start) over the step at Gauss point g.
Eigen::Vector3d erosion_point_strain_increment(const NodeCoordinates& x_m, const ErosionVector& now,
                                               const ErosionVector& old, int gauss_point);

// sqrt(2/3 e : e), e the deviator of a plane-strain strain (xx, yy, gamma_xy in plane, zz out).
double equivalent_shear_strain(const Eigen::Vector3d& in_plane_strain, double out_of_plane_strain);
// The equivalent plastic shear strain of a step at a point: of the strain increment less its
// elastic part, the stress increment over the point's elastic moduli (the strains of erosion
// and the skeleton's plastic flow; linear elasticity's share is zero). Plane strain: the
// out-of-plane strain increment is zero, its elastic part is not.
double plastic_shear_increment(const Eigen::Vector3d& strain_increment, const PointStressState& stress_increment_Pa,
                               const SkeletonPoint& start);

struct ErosionElementSystem {
  ErosionVector residual;
  ErosionMatrix jacobian;
  ErosionVector magnitude;  // per row, the sum of the magnitudes of its terms (Newton's scale)
};

// outflow_sides: bit s set when side s (corner s to corner s + 1) discharges fines.
ErosionElementSystem erosion_element(const NodeCoordinates& x_m, const ErosionMaterial& material,
                                     const ErosionVector& now, const ErosionVector& old, double dt_s,
                                     const ErosionPointState& skeleton_start, unsigned outflow_sides);

// The derived fields at a reference point.
struct ErosionPointFields {
  double volume_ratio;      // J = 1 + eps_v
  double porosity;          // phi
  double concentration;     // c
  double fines_content;     // f_c (Eq 7.8)
  double permeability_m_s;  // k
  double flux_m_s;          // |q|
  double mean_stress_Pa;    // p' (compression positive)
  double erosion_rate_1_s;  // n_hat
};
ErosionPointFields erosion_point_fields(const NodeCoordinates& x_m, const ErosionMaterial& material,
                                        const ErosionVector& now, const Eigen::Vector2d& xi,
                                        const SkeletonPoint& skeleton);

// The element's fines volumes per unit thickness [m^2]: attached to the skeleton,
// int [(1 - phi) J - (1 - phi_0)(1 - f_c0)], and fluidised, int c phi J (the 3 x 3 rule of
// the residuals); and the rate of discharge through its outflow sides [m^2/s].
struct ElementFines {
  double attached_m2;
  double fluidised_m2;
  double discharge_m2_s;
};
ElementFines element_fines(const NodeCoordinates& x_m, const ErosionMaterial& material, const ErosionVector& now,
                           unsigned outflow_sides);

}  // namespace suffusion::fem
