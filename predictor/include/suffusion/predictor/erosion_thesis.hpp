// The thesis erosion law: mass loss ratio (thesis Eq 6.1), final mass loss (Eq 6.2), rate
// (Eq 6.18) and volume exchange rate (Eq 6.21).
//
//   k      = lambda_e v_f^a_e (p'/p_ref)^b_e                          rate constant [1/s]
//   m_inf  = m_0 exp(L_1 p'/p_ref + L_2 (eta/M_p)^c_e) g(v_f)         (6.2)
//   g(v_f) = 1 / (1 + exp(-s (v_f - v_fc)))                           onset with velocity
//   dm_e/dt = k (m_inf - m_e)                                          (6.18)
//   m_e(t)  = m_inf [1 - exp(-k t)]   constant inputs, m_e(0) = 0      (6.1)
//   n_hat   = f_c0 dm_e/dt                                             (6.21), > 0 erodes
//
// Symbols and SI units: v_f seepage (Darcy) velocity [m/s]; p' mean effective stress [Pa];
// p_ref reference stress [Pa]; eta = q/p' [-]; M_p peak stress ratio [-]; m_e, m_inf, m_0
// fractions of the initial fines mass [-]; lambda_e [s^-1 (m/s)^-a_e]; s [s/m]; v_fc [m/s];
// f_c0 initial fines content [-]; n_hat [1/s].
//
// Sign of the onset term: Eq 6.2 prints 1 + exp(L_3 (v_f - v_fc)). Table 6.3 gives L_3 = +8.3
// and Table 6.4 gives L_3 = -0.4, while the text (§6.2.3) requires m_inf to rise with seepage
// velocity toward m_0. We therefore use the steepness s > 0 with g rising in v_f: s = -L_3 for
// Table 6.4 (Eq 6.2 as printed) and s = +L_3 for Table 6.3 (whose sign follows the opposite
// convention). The units of each table are recorded with its parameter set below.
//
// Cap: no more fines can erode than there are, so m_inf = min(Eq 6.2, 1). Table 6.4's
// m_0 = 3.84 reaches the cap at seepage velocities near v_fc; there the derivatives through
// m_inf are zero.
#pragma once

#include "suffusion/predictor/parameter_check.hpp"

namespace suffusion {

struct ThesisErosionParams {
  double rate_coefficient = 0.0;          // lambda_e [s^-1 (m/s)^-a_e]
  double velocity_exponent = 0.0;         // a_e [-]
  double stress_exponent = 0.0;           // b_e [-]
  double reference_stress_Pa = 0.0;       // p_ref
  double max_final_loss = 0.0;            // m_0 [-], a fraction of the initial fines
  double stress_coefficient = 0.0;        // L_1 [-]
  double stress_ratio_coefficient = 0.0;  // L_2 [-]
  double stress_ratio_exponent = 0.0;     // c_e [-]
  double onset_steepness_s_m = 0.0;       // s [s/m], > 0
  double critical_velocity_m_s = 0.0;     // v_fc
};

// The state of loading the law responds to.
struct ErosionConditions {
  double seepage_velocity_m_s = 0.0;  // v_f >= 0
  double mean_stress_Pa = 0.0;        // p' > 0
  double stress_ratio = 0.0;          // eta = q/p' >= 0
  double peak_stress_ratio = 0.0;     // M_p > 0
};

// Partial derivatives of the mass-loss rate dm_e/dt [1/s] with respect to the state and
// inputs, and to every parameter (for calibration and for Newton Jacobians in fem_ref).
struct ThesisErosionRateDerivatives {
  double mass_loss = 0.0;              // d/dm_e                [1/s]
  double seepage_velocity = 0.0;       // d/dv_f                [1/m]
  double mean_stress = 0.0;            // d/dp'                 [1/(Pa s)]
  double stress_ratio = 0.0;           // d/deta                [1/s]
  double peak_stress_ratio = 0.0;      // d/dM_p                [1/s]
  ThesisErosionParams parameters;      // d/d(each parameter), same field names
};

ParameterCheck check(const ThesisErosionParams& params);
// Conditions outside the law's domain (negative velocity or stress ratio, p' <= 0, M_p <= 0,
// non-finite values).
ParameterCheck check(const ErosionConditions& conditions);

double rate_constant(const ThesisErosionParams& params, const ErosionConditions& conditions);
double final_mass_loss(const ThesisErosionParams& params, const ErosionConditions& conditions);

// dm_e/dt at mass loss ratio m_e (Eq 6.18).
double mass_loss_rate(const ThesisErosionParams& params, const ErosionConditions& conditions,
                      double mass_loss);

// n_hat (Eq 6.21) for initial fines content f_c0.
double volume_exchange_rate(const ThesisErosionParams& params,
                            const ErosionConditions& conditions, double mass_loss,
                            double initial_fines_content);

// m_e after dt under constant conditions: the exact solution of Eq 6.18,
// m_inf - (m_inf - m_e) exp(-k dt). From m_e = 0 it is Eq 6.1.
double advance_mass_loss(const ThesisErosionParams& params, const ErosionConditions& conditions,
                         double mass_loss, double dt_s);

// The law at fixed p' and eta with its stress factors computed once (the element model holds
// one between stress changes; the forms above build one per call).
struct ThesisErosionAtStress {
  ThesisErosionParams params;
  double mean_stress_Pa;   // p'
  double stress_ratio;     // eta
  double stress_factor;    // (p'/p_ref)^b_e of Eq 6.1
  double stress_term;      // m_0 exp(L_1 p'/p_ref) of Eq 6.2
};
ThesisErosionAtStress at_stress(const ThesisErosionParams& params, double mean_stress_Pa,
                                double stress_ratio);
double rate_constant(const ThesisErosionAtStress& at, double seepage_velocity_m_s);
double final_mass_loss(const ThesisErosionAtStress& at, double seepage_velocity_m_s,
                       double peak_stress_ratio);
double mass_loss_rate(const ThesisErosionAtStress& at, double seepage_velocity_m_s,
                      double peak_stress_ratio, double mass_loss);

// Derivatives are exact where the law is differentiable. At v_f = 0 with a_e < 1, or
// eta = 0 with c_e < 1, the derivative is infinite and returned as +inf (one-sided limit).
ThesisErosionRateDerivatives mass_loss_rate_derivatives(const ThesisErosionParams& params,
                                                        const ErosionConditions& conditions,
                                                        double mass_loss);

// Table 6.3 of the thesis, fitted to its CFD-DEM runs (time in s, m in %, v_fc in cm/s, k0 of
// Table 6.2 read in m/s): lambda_e = 178.5 read with v_f in m/s (the reading that gives
// time constants of a fraction of a second, so that runs level off well within their 8.5 s;
// with v_f in cm/s they would level off within milliseconds), a_e = 0.75, b_e = 0.2,
// p_ref = 50 kPa, m_0 = 18.7 % -> 0.187, L_1 = -0.15, L_2 = 0.4, c_e = 1,
// s = 8.3 per cm/s -> 830 s/m, v_fc = 0.8 cm/s. Used with M_p = 0.85 (the DEM peak ratio).
ThesisErosionParams thesis_table_6_3_cfd_dem();
inline constexpr double thesis_table_6_3_peak_stress_ratio = 0.85;

// Table 6.4 of the thesis, fitted to the laboratory tests GS-C-1 and GS-C-5 (time in minutes,
// v_f in cm/s, m a fraction): lambda_e = 1 min^-1 (cm/s)^-0.87 -> 100^0.87/60 s^-1 (m/s)^-0.87
// (with v_f in cm/s and t in minutes, time constants come out at tens of minutes, as in the
// 10-min stages of the tests), a_e = 0.87, b_e = -1.5, p_ref = 50 kPa (§6.2.3; the table does
// not list it), m_0 = 3.84 read as a fraction (read in % the final loss would stay below 1 %,
// far from the measured losses), L_1 = -0.05, L_2 = 0.7, c_e = 8,
// s = -L_3 = 0.4 per cm/s -> 40 s/m, v_fc = 4.2 cm/s.
ThesisErosionParams thesis_table_6_4_laboratory();

}  // namespace suffusion
