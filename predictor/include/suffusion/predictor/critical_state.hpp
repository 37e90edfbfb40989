// The fines-dependent critical-state model of thesis §6.3.3 (after Yin et al. 2018 and
// Yang et al. 2020b), in the (p', q) invariants, for drained loading and for the
// constant-stress strains that erosion causes.
//
//   G = G_0 (2.97 - e)^2 / (1 + e) (p'/p_at)^n,  K = K_0 (same)           (6.31), (6.32)
//   e_c = e_c0(f_c) - lambda (p'/p_at)^xi                                   (6.33)
//   e_c0 = [e_hc (1 - f_c) + a f_c] (1 - tanh[zeta (f_c - f_th)]) / 2
//        + e_hf [f_c + (1 - f_c) / R_d^m] (1 + tanh[zeta (f_c - f_th)]) / 2  (6.40)
//   tan phi_p = (e_c/e)^n_p tan phi_c,  tan phi_pt = (e/e_c)^n_d tan phi_c  (6.34), (6.35)
//   M = 6 sin phi / (3 - sin phi) for M_p and M_pt                          (6.36), (6.37)
//   D = A_d (M_pt - eta) [1 - exp(-d eta)]    d eps_v^in = D d eps_d         (6.38)
//   d p' = K (d eps_v - D d eps_d)                                          (6.39)
//   d q  = 3 G (1 - eta/M_p) d eps_d + eta d p'                             (6.24)-(6.26)
//
// Eq 6.26/6.29 print 3G (p' - q/M_p) d eps_d, which is not dimensionally consistent; the
// form above follows from Eqs 6.24-6.25 with G_eta = 3G/p' (thesis, below Eq 6.24).
// Compression positive (conventions.hpp): eps_v > 0 compacts, d e = -(1 + e) d eps_v;
// eps_d = 2 (eps_a - eps_r) / 3 in triaxial conditions. Stresses in Pa, angles in radians.
//
// The thesis text swaps the names of G_0 and K_0 below Eq 6.32; Table 6.4 gives
// K_0 = 50 MPa and G_0 = 16.7 MPa, which we use as bulk and shear references.
#pragma once

#include "suffusion/predictor/parameter_check.hpp"

namespace suffusion {

inline constexpr double atmospheric_pressure_Pa = 101325.0;  // p_at

struct CriticalStateParams {
  double bulk_modulus_ref_Pa = 0.0;       // K_0
  double shear_modulus_ref_Pa = 0.0;      // G_0
  double elastic_exponent = 0.0;          // n [-]
  double peak_interlocking = 0.0;         // n_p [-]
  double dilatancy_interlocking = 0.0;    // n_d [-]
  double dilatancy_magnitude = 0.0;       // A_d [-]
  double dilatancy_rate = 0.0;            // d [-]
  double critical_friction_angle = 0.0;   // phi_c [rad]
  double coarse_critical_void_ratio = 0.0;  // e_hc,cr0: pure coarse skeleton (f_c = 0)
  double fine_critical_void_ratio = 0.0;    // e_hf,cr0: pure fines (f_c = 1)
  double csl_slope = 0.0;                   // lambda [-]
  double csl_exponent = 0.0;                // xi [-]
  double fines_filling = 0.0;               // a [-] of Eq 6.40
  double size_ratio_exponent = 0.0;         // m [-] of Eq 6.40
  double transition_sharpness = 0.0;        // zeta [-]
  double threshold_fines_content = 0.0;     // f_th [-]
  double size_ratio = 0.0;                  // R_d = mean coarse size / mean fine size [-]
};

// Thesis Table 6.4 (HK-CDG mixture), with zeta, f_th and R_d, which the table does not give,
// chosen as documented in docs/critical-state-model.md.
CriticalStateParams thesis_table_6_4_critical_state();
// Thesis Table 7.1, the dam of §7.4 (after Yang et al. 2020a): Table 6.4's set with
// e_hc,cr0 = 0.805, e_hf,cr0 = 1.03, xi = 0.19, lambda = 0.081.
CriticalStateParams thesis_table_7_1_critical_state();

ParameterCheck check(const CriticalStateParams& params);

struct SoilState {
  double void_ratio = 0.0;       // e
  double fines_content = 0.0;    // f_c
  double mean_stress_Pa = 0.0;   // p' > 0
  double deviatoric_stress_Pa = 0.0;  // q
};

ParameterCheck check(const SoilState& state);

struct ElasticModuli {
  double bulk_Pa;
  double shear_Pa;
};

struct StrengthRatios {
  double peak;              // M_p
  double phase_transition;  // M_pt
};

ElasticModuli elastic_moduli(const CriticalStateParams& params, const SoilState& state);
double critical_void_ratio_reference(const CriticalStateParams& params, double fines_content);
double critical_void_ratio(const CriticalStateParams& params, const SoilState& state);
StrengthRatios strength_ratios(const CriticalStateParams& params, const SoilState& state);
double stress_ratio_from_friction_angle(double angle_rad);  // 6 sin phi / (3 - sin phi)
double dilatancy(const CriticalStateParams& params, double stress_ratio,
                 double phase_transition_ratio);  // D of Eq 6.38

// Slopes at fixed p' and q, for the element model's rates (analytic; tested against
// central differences): d e_c0 / d f_c of Eq 6.40, d(K, G)/de of Eqs 6.31-6.32, and
// dM_p/de, dM_p/df_c of Eqs 6.34 and 6.36.
double critical_void_ratio_reference_slope(const CriticalStateParams& params, double fines_content);
ElasticModuli elastic_moduli_void_ratio_slope(const CriticalStateParams& params, const SoilState& state);
struct PeakRatioSlopes {
  StrengthRatios ratios;                     // M_p, M_pt at the state
  double peak_by_void_ratio;                 // dM_p/de
  double peak_by_fines_content;              // dM_p/df_c
  double critical_void_ratio_by_fines_content;  // de_c/df_c
};
PeakRatioSlopes peak_ratio_slopes(const CriticalStateParams& params, const SoilState& state);

// The same functions with what depends only on the parameters and the stresses computed once
// (the element model holds one between stress changes; the forms above build one per call).
struct CriticalStateAtStress {
  CriticalStateParams params;
  double mean_stress_Pa;              // p'
  double deviatoric_stress_Pa;        // q
  double pressure_factor;             // (p'/p_at)^n of Eqs 6.31-6.32
  double csl_shift;                   // lambda (p'/p_at)^xi of Eq 6.33
  double fine_skeleton_factor;        // R_d^-m of Eq 6.40
  double tan_critical;                // tan phi_c
  double dilatancy_factor;            // 1 - exp(-d eta) of Eq 6.38
};
CriticalStateAtStress at_stress(const CriticalStateParams& params, double mean_stress_Pa,
                                double deviatoric_stress_Pa);
ElasticModuli elastic_moduli(const CriticalStateAtStress& at, double void_ratio);
ElasticModuli elastic_moduli_void_ratio_slope(const CriticalStateAtStress& at, double void_ratio);
double critical_void_ratio(const CriticalStateAtStress& at, double fines_content);
StrengthRatios strength_ratios(const CriticalStateAtStress& at, double void_ratio, double fines_content);
PeakRatioSlopes peak_ratio_slopes(const CriticalStateAtStress& at, double void_ratio, double fines_content);
double dilatancy(const CriticalStateAtStress& at, double phase_transition_ratio);

// d p' and d q for strain increments (d eps_v, d eps_d) at `state`: the tangent
// [[K, -K D], [eta K, 3 G (1 - eta/M_p) - eta K D]].
struct InvariantTangent {
  double p_v, p_d;  // d p' / d eps_v, d p' / d eps_d
  double q_v, q_d;  // d q  / d eps_v, d q  / d eps_d
};
InvariantTangent invariant_tangent(const CriticalStateParams& params, const SoilState& state);

// Strains at constant stresses when erosion changes e and f_c (thesis Eqs 6.41-6.43): from
// `before` to `after` (same p', q; new e and f_c), the shear strain increment
//   d eps_d = -(M_p/G_eta ln[(M_p - eta)/M_p])_after + (same)_before,  G_eta = 3G/p',
// and d eps_v = -(p'/K^2) dK + D d eps_d (Eq 6.42). Requires eta < M_p in both states
// (otherwise the sample has failed: the increments are returned as +inf).
struct StrainIncrement {
  double volumetric;  // d eps_v
  double shear;       // d eps_d
};
StrainIncrement constant_stress_strain_increment(const CriticalStateParams& params,
                                                 const SoilState& before, const SoilState& after);

// The same at stresses held fixed (CriticalStateAtStress), from the terms of each state: a
// march at fixed p', q (the dam model's cells) computes a state's terms once and reuses a
// step's `after` as the next step's `before`.
struct ConstantStressTerms {
  double mobilised_shear;  // M_p/G_eta ln[(M_p - eta)/M_p]; -inf at or past M_p
  double bulk_modulus_Pa;  // K
  double dilatancy;        // D at the state's M_pt
};
ConstantStressTerms constant_stress_terms(const CriticalStateAtStress& at, double void_ratio,
                                          double fines_content);
// `after` at the stresses of `at` (p' of Eq 6.42).
StrainIncrement constant_stress_strain_increment(const CriticalStateAtStress& at,
                                                 const ConstantStressTerms& before,
                                                 const ConstantStressTerms& after);

// The terms at stresses held for a whole march (the dam model's cells), with eta and D's factor
// 1 - exp(-d eta) of Eq 6.38 also computed once, as constant_stress_terms computes them (eta
// first, unlike CriticalStateAtStress::dilatancy_factor), so that both give the same bits.
struct ConstantStressAtStress {
  CriticalStateAtStress at;
  double stress_ratio;      // eta = q/p'
  double dilatancy_factor;  // 1 - exp(-d eta)
};
ConstantStressAtStress constant_stress_at(const CriticalStateParams& params, double mean_stress_Pa,
                                          double deviatoric_stress_Pa);
ConstantStressTerms constant_stress_terms(const ConstantStressAtStress& at, double void_ratio,
                                          double fines_content);

}  // namespace suffusion
