// Fluid-particle drag on one sphere (thesis §2.3.3): f_d = 1/2 C_D rho_f A' |w| w (Eq 2.8) with
// A' = pi d^2 / 4, w = u_f - v_p the interstitial fluid velocity relative to the sphere and
// Re_p = rho_f |w| d / mu (Eq 2.9). The laws, for spheres (sphericity 1), alpha_f the fluid
// fraction of the cell and alpha_s = 1 - alpha_f:
//   Ergun (Eq 2.10):        C_D = 200 alpha_s / (alpha_f Re_p) + 7/3           (dense beds)
//   Wen-Yu (Eq 2.12):       C_D = alpha_f^-1.65 max(24 / (alpha_f Re_p)
//                                 [1 + 0.15 (alpha_f Re_p)^0.687], 0.44)       (dilute)
//   Gidaspow-Lu (2.13-14):  psi C_Ergun + (1 - psi) C_Wen-Yu,
//                           psi = arctan(150 * 1.75 (0.8 - alpha_f)) / pi + 0.5
//   Di Felice (1994):       C_D = (0.63 + 4.8 / sqrt(alpha_f Re_p))^2 alpha_f^(2 - chi),
//                           chi = 3.7 - 0.65 exp(-(1.5 - log10(alpha_f Re_p))^2 / 2)
// Ergun's C_D is Ergun's bed equation per sphere: summed over a cell's spheres, the drag per
// fluid volume, n f_d / alpha_f, is 150 alpha_s^2 mu U / (alpha_f^3 d^2) + 1.75 alpha_s rho U^2 /
// (alpha_f^3 d) with U = alpha_f |w| the superficial velocity (tested).
//
// C_D diverges as 1/Re_p at rest, the force does not: the laws are evaluated as C_D Re_p, and
// f_d = (pi / 8) mu d (C_D Re_p) w, finite and smooth down to w = 0.
#pragma once

#include <Eigen/Core>

namespace suffusion::cfd {

enum class DragLaw { ergun, wen_yu, gidaspow_lu, di_felice };
const char* drag_law_name(DragLaw law);

struct Fluid {
  double density_kg_m3 = 998.0;     // thesis Table 3.2
  double viscosity_Pa_s = 1.0e-3;   // dynamic
};

// Re_p of Eq 2.9.
double particle_reynolds(const Fluid& fluid, double diameter_m, double relative_speed_m_s);

// C_D Re_p of the law; fluid_fraction in (0, 1].
double drag_coefficient_times_reynolds(DragLaw law, double fluid_fraction, double reynolds);

// The Gidaspow-Lu blending weight psi of Eq 2.14 (the Ergun share).
double gidaspow_lu_weight(double fluid_fraction);

// f_d on the sphere (Eq 2.8), and its momentum-exchange coefficient K = |f_d| / |w| [kg/s]
// that a semi-implicit coupling uses.
Eigen::Vector3d drag_force_N(DragLaw law, const Fluid& fluid, double fluid_fraction, double diameter_m,
                             const Eigen::Vector3d& relative_velocity_m_s);
double drag_exchange_kg_s(DragLaw law, const Fluid& fluid, double fluid_fraction, double diameter_m,
                          double relative_speed_m_s);

}  // namespace suffusion::cfd
