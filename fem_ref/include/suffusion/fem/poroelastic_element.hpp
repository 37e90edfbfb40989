// The mixed plane-strain element of Biot consolidation: displacement on the 8-node
// serendipity functions, pore pressure on the 4 corner nodes (thesis Eq 7.18; Q8/Q4 meets the
// inf-sup condition, so the undrained limit has no pressure modes). The erosion fields of
// thesis §7.3 (porosity, fluidised fines, Darcy flux) build on this element.
//
// Signs inside the FEM: strain extension positive, stress tension positive (B^T sigma), pore
// pressure p_w compression positive; total stress sigma = sigma' - alpha p_w m. The
// soil-mechanics convention of suffusion/predictor/conventions.hpp (compression positive) is
// applied where the FEM calls the predictor.
//
// Balance laws (no body force; p_w is the excess pore pressure):
//   div sigma = 0,
//   alpha d(eps_v)/dt + S dp_w/dt + div q = 0,   q = -(k / gamma_w) grad p_w   (Darcy),
// discretised in time by backward Euler. The fluid residual is multiplied by dt (a volume per
// step), so dt = 0 is the undrained response to a sudden load:
//   R_u = int B^T (sigma'_0 + D eps - alpha p_w m) dA - f_ext
//   R_p = int N_p^T [alpha m^T B (u - u_old) + S (p_w - p_w,old)] dA + dt int grad N_p^T (k/gamma_w) grad p_w dA + dt Q_out.
#pragma once

#include <Eigen/Core>
#include <array>

#include "suffusion/fem/linear_elasticity.hpp"
#include "suffusion/fem/shape_functions.hpp"

namespace suffusion::fem {

struct PoroelasticMaterial {
  double young_modulus_Pa = 1e7;           // drained skeleton
  double poisson_ratio = 0.3;              // drained skeleton
  double biot_coefficient = 1.0;           // alpha
  double storage_1_Pa = 0.0;               // S = phi / K_f + (alpha - phi) / K_s; 0: incompressible
  double hydraulic_conductivity_m_s = 1e-6;  // k
  double water_unit_weight_N_m3 = 9810.0;    // gamma_w

  double mobility_m2_Pa_s() const { return hydraulic_conductivity_m_s / water_unit_weight_N_m3; }
  LinearElasticity skeleton() const { return {young_modulus_Pa, poisson_ratio}; }
  double shear_modulus_Pa() const { return skeleton().shear_modulus_Pa(); }
  double constrained_modulus_Pa() const { return skeleton().constrained_modulus_Pa(); }
  Eigen::Matrix3d plane_strain_stiffness_Pa() const { return skeleton().plane_strain_stiffness_Pa(); }
};

inline constexpr int element_displacement_dofs = 16;  // (x, y) at nodes 0-7
inline constexpr int element_pressure_dofs = 4;       // corners 0-3
inline constexpr int element_dofs = element_displacement_dofs + element_pressure_dofs;

using ElementVector = Eigen::Matrix<double, element_dofs, 1>;
using ElementMatrix = Eigen::Matrix<double, element_dofs, element_dofs>;
using ElementCoordinates = NodeCoordinates;

// The element's unknowns now and at the end of the previous step, in local order:
// u_x0, u_y0, ..., u_x7, u_y7, p_0, ..., p_3.
struct ElementSystem {
  ElementVector residual;   // internal part (f_ext is added by the assembly)
  ElementMatrix jacobian;   // d residual / d unknowns
  // Per row, the sum of the magnitudes of the terms that make up the residual: the scale
  // against which Newton's convergence is judged.
  ElementVector magnitude;
};

// The effective stress at the 3 x 3 Gauss points (gauss_square(3) order) before any
// displacement: sigma' = sigma'_0 + D eps (the geostatic state of a dam's foundation).
using GaussPointStresses = std::array<Eigen::Vector3d, 9>;

ElementSystem poroelastic_element(const ElementCoordinates& x_m, const PoroelasticMaterial& material,
                                  const ElementVector& now, const ElementVector& old, double dt_s,
                                  const GaussPointStresses* initial_stress_Pa = nullptr);

// Stress (tension positive, Voigt xx, yy, xy) and the effective part at a reference point.
struct PointStress {
  Eigen::Vector3d effective_Pa;
  Eigen::Vector3d total_Pa;
  double pore_pressure_Pa;
};
PointStress element_stress(const ElementCoordinates& x_m, const PoroelasticMaterial& material,
                           const ElementVector& now, const Eigen::Vector2d& xi);

}  // namespace suffusion::fem
