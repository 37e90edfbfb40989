// The critical-state model (critical_state.hpp) for a general stress state, as fem_ref calls
// it at Gauss points: the invariant tangent acts along the current deviatoric direction
// n = s / |s| (flow along the deviatoric direction), and strain in deviatoric directions
// orthogonal to n is elastic with modulus 2G.
//
//   d eps_v = tr(d eps),  d e = d eps - d eps_v I / 3,  d eps_d = sqrt(2/3) n : d e
//   d sigma' = d p' I + sqrt(2/3) d q n + 2 G (d e - (n : d e) n)
//
// with d p', d q from the invariant tangent. Under triaxial conditions
// (sigma' = diag(sigma_a, sigma_r, sigma_r), d eps = diag(d eps_a, d eps_r, d eps_r)) this is
// exactly the triaxial model: n : d e = sqrt(2/3) (d eps_a - d eps_r), and the orthogonal
// part vanishes. At q = 0 the direction of the strain deviator is used. Compression positive.
#pragma once

#include <Eigen/Core>

#include "suffusion/predictor/critical_state.hpp"

namespace suffusion {

// p' = tr(sigma')/3 and q = sqrt(3/2 s:s) of a symmetric effective stress tensor [Pa].
struct StressInvariants {
  double mean_stress_Pa;
  double deviatoric_stress_Pa;
};
StressInvariants invariants(const Eigen::Matrix3d& effective_stress);

// The effective stress increment for strain increment d_strain at stress `effective_stress`,
// void ratio e and fines content f_c.
Eigen::Matrix3d stress_increment(const CriticalStateParams& params,
                                 const Eigen::Matrix3d& effective_stress, double void_ratio,
                                 double fines_content, const Eigen::Matrix3d& d_strain);

// The stress held to the peak strength q <= M_p p' (Eq 6.34, M_p at the stress's e and f_c),
// with p' and M_p taken at max(p', floor_Pa): beyond it, the deviator scaled down at constant
// p'. A cohesionless skeleton carries no more than its peak; an explicit solver sheds the
// excess onto the neighbours through equilibrium in its next step. The floor is the one below
// which a solver gives the skeleton the stiffness at floor_Pa: held to nothing there, an
// unconfined surface point would shed all the deviator it stiffens into at every step.
Eigen::Matrix3d within_peak_strength(const CriticalStateParams& params, const Eigen::Matrix3d& effective_stress,
                                     double void_ratio, double fines_content, double floor_Pa);

// eta / M_p = q / (M_p p'): the share of the peak strength a stress mobilises (1 at the peak),
// with p' and M_p at max(p', floor_Pa) (a cohesionless soil near p' = 0 has next to none).
double mobilised_strength(const CriticalStateParams& params, const Eigen::Matrix3d& effective_stress,
                          double void_ratio, double fines_content, double floor_Pa);

}  // namespace suffusion
