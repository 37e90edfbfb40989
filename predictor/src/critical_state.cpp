#include "suffusion/predictor/critical_state.hpp"

#include <cmath>
#include <limits>

#include "suffusion/predictor/parameter_tables.hpp"
#include "power_law.hpp"

namespace suffusion {

CriticalStateParams thesis_table_6_4_critical_state() {
  CriticalStateParams p;
  set_defaults(critical_state_parameters, p);
  return p;
}

CriticalStateParams thesis_table_7_1_critical_state() {
  CriticalStateParams p = thesis_table_6_4_critical_state();
  p.coarse_critical_void_ratio = 0.805;
  p.fine_critical_void_ratio = 1.03;
  p.csl_exponent = 0.19;
  p.csl_slope = 0.081;
  return p;
}

ParameterCheck check(const CriticalStateParams& p) { return check_against(critical_state_parameters, p); }

ParameterCheck check(const SoilState& s) {
  // 2.97 bounds the void ratios for which Eqs 6.31-6.32 give a stiffness that falls with e.
  if (!(s.void_ratio > 0.0 && s.void_ratio < 2.97)) {
    return ParameterProblem{"void_ratio", s.void_ratio, "0 < e < 2.97"};
  }
  if (auto e = require_fraction_below_one("fines_content", s.fines_content)) return e;
  if (auto e = require_positive("mean_stress_Pa", s.mean_stress_Pa)) return e;
  return require_non_negative("deviatoric_stress_Pa", s.deviatoric_stress_Pa);
}

namespace {
// tanh x = 1 - 2 / (exp(2x) + 1): one exp, cheaper than std::tanh, exact to rounding and
// saturating to +-1 without overflow trouble.
double tanh_of(double x) { return 1.0 - 2.0 / (std::exp(2.0 * x) + 1.0); }

using detail::integer_aware_pow;

// 1 - exp(-d eta) of Eq 6.38 from eta (CriticalStateAtStress's factor takes -d q / p' instead,
// another rounding): the constant-stress terms use this one, fem_ref's dam being compared bit for bit.
double dilatancy_factor_of(const CriticalStateParams& p, double eta) {
  return 1.0 - std::exp(-p.dilatancy_rate * eta);
}
// D of Eq 6.38 from eta and that factor.
double dilatancy_of(const CriticalStateParams& p, double eta, double factor, double m_pt) {
  return p.dilatancy_magnitude * (m_pt - eta) * factor;
}

// 6 sin phi / (3 - sin phi) for tan phi = x, with sin(atan x) = x / sqrt(1 + x^2); and its
// slope in x.
double stress_ratio_from_tangent(double x) {
  const double sine = x / std::sqrt(1.0 + x * x);
  return 6.0 * sine / (3.0 - sine);
}
double stress_ratio_from_tangent_slope(double x) {
  const double root = std::sqrt(1.0 + x * x);
  const double sine = x / root;
  return 18.0 / ((3.0 - sine) * (3.0 - sine)) / (root * root * root);
}

// The two skeletons of Eq 6.40 and the tanh weight between them.
struct CriticalVoidRatioTerms {
  double coarse, fine, weight;  // e_c0 = coarse (1 - weight)/2 + fine (1 + weight)/2
};
// R_d^-m of Eq 6.40.
double fine_skeleton_factor(const CriticalStateParams& p) { return 1.0 / std::pow(p.size_ratio, p.size_ratio_exponent); }

CriticalVoidRatioTerms critical_void_ratio_terms(const CriticalStateParams& p, double fine_factor, double f_c) {
  return {p.coarse_critical_void_ratio * (1.0 - f_c) + p.fines_filling * f_c,
          p.fine_critical_void_ratio * (f_c + (1.0 - f_c) * fine_factor),
          tanh_of(p.transition_sharpness * (f_c - p.threshold_fines_content))};
}
double critical_void_ratio_reference(const CriticalVoidRatioTerms& t) {
  return t.coarse * 0.5 * (1.0 - t.weight) + t.fine * 0.5 * (1.0 + t.weight);
}
// d e_c0 / d f_c of Eq 6.40, from its terms.
double critical_void_ratio_reference_slope(const CriticalStateParams& p, double fine_factor,
                                           const CriticalVoidRatioTerms& t) {
  const double coarse_slope = p.fines_filling - p.coarse_critical_void_ratio;
  const double fine_slope = p.fine_critical_void_ratio * (1.0 - fine_factor);
  const double weight_slope = p.transition_sharpness * (1.0 - t.weight * t.weight);
  return coarse_slope * 0.5 * (1.0 - t.weight) + fine_slope * 0.5 * (1.0 + t.weight) +
         (t.fine - t.coarse) * 0.5 * weight_slope;
}
}  // namespace

CriticalStateAtStress at_stress(const CriticalStateParams& p, double mean_stress_Pa,
                                double deviatoric_stress_Pa) {
  const double pressure = mean_stress_Pa / atmospheric_pressure_Pa;
  return {p,
          mean_stress_Pa,
          deviatoric_stress_Pa,
          std::pow(pressure, p.elastic_exponent),
          p.csl_slope * std::pow(pressure, p.csl_exponent),
          fine_skeleton_factor(p),
          std::tan(p.critical_friction_angle),
          1.0 - std::exp(-p.dilatancy_rate * deviatoric_stress_Pa / mean_stress_Pa)};
}

ElasticModuli elastic_moduli(const CriticalStateAtStress& c, double e) {
  const double factor = (2.97 - e) * (2.97 - e) / (1.0 + e) * c.pressure_factor;
  return {c.params.bulk_modulus_ref_Pa * factor, c.params.shear_modulus_ref_Pa * factor};
}

ElasticModuli elastic_moduli_void_ratio_slope(const CriticalStateAtStress& c, double e) {
  const double a = 2.97 - e;
  const double slope = -(2.0 * a * (1.0 + e) + a * a) / ((1.0 + e) * (1.0 + e)) * c.pressure_factor;
  return {c.params.bulk_modulus_ref_Pa * slope, c.params.shear_modulus_ref_Pa * slope};
}

double critical_void_ratio(const CriticalStateAtStress& c, double f_c) {
  return critical_void_ratio_reference(critical_void_ratio_terms(c.params, c.fine_skeleton_factor, f_c)) -
         c.csl_shift;
}

StrengthRatios strength_ratios(const CriticalStateAtStress& c, double e, double f_c) {
  const double density = critical_void_ratio(c, f_c) / e;  // e_c / e > 1: dense
  const CriticalStateParams& p = c.params;
  return {stress_ratio_from_tangent(integer_aware_pow(density, p.peak_interlocking) * c.tan_critical),
          stress_ratio_from_tangent(integer_aware_pow(1.0 / density, p.dilatancy_interlocking) * c.tan_critical)};
}

PeakRatioSlopes peak_ratio_slopes(const CriticalStateAtStress& c, double e, double f_c) {
  const CriticalStateParams& p = c.params;
  const CriticalVoidRatioTerms t = critical_void_ratio_terms(p, c.fine_skeleton_factor, f_c);
  const double e_c = critical_void_ratio_reference(t) - c.csl_shift;
  const double density = e_c / e;
  const double x = integer_aware_pow(density, p.peak_interlocking) * c.tan_critical;  // tan phi_p
  const double m_by_x = stress_ratio_from_tangent_slope(x);
  const double e_c_by_f = critical_void_ratio_reference_slope(p, c.fine_skeleton_factor, t);
  // x = (e_c/e)^n_p tan phi_c: dx/de = -n_p x / e, dx/df_c = n_p x / e_c de_c/df_c.
  return {{stress_ratio_from_tangent(x),
           stress_ratio_from_tangent(integer_aware_pow(1.0 / density, p.dilatancy_interlocking) * c.tan_critical)},
          m_by_x * (-p.peak_interlocking * x / e),
          m_by_x * (p.peak_interlocking * x / e_c * e_c_by_f),
          e_c_by_f};
}

ElasticModuli elastic_moduli(const CriticalStateParams& p, const SoilState& s) {
  return elastic_moduli(at_stress(p, s.mean_stress_Pa, s.deviatoric_stress_Pa), s.void_ratio);
}

ElasticModuli elastic_moduli_void_ratio_slope(const CriticalStateParams& p, const SoilState& s) {
  return elastic_moduli_void_ratio_slope(at_stress(p, s.mean_stress_Pa, s.deviatoric_stress_Pa),
                                         s.void_ratio);
}

double critical_void_ratio_reference(const CriticalStateParams& p, double f_c) {
  return critical_void_ratio_reference(critical_void_ratio_terms(p, fine_skeleton_factor(p), f_c));
}

double critical_void_ratio_reference_slope(const CriticalStateParams& p, double f_c) {
  const double factor = fine_skeleton_factor(p);
  return critical_void_ratio_reference_slope(p, factor, critical_void_ratio_terms(p, factor, f_c));
}

double critical_void_ratio(const CriticalStateParams& p, const SoilState& s) {
  return critical_void_ratio(at_stress(p, s.mean_stress_Pa, s.deviatoric_stress_Pa), s.fines_content);
}

double stress_ratio_from_friction_angle(double angle_rad) {
  const double s = std::sin(angle_rad);
  return 6.0 * s / (3.0 - s);
}

StrengthRatios strength_ratios(const CriticalStateParams& p, const SoilState& s) {
  return strength_ratios(at_stress(p, s.mean_stress_Pa, s.deviatoric_stress_Pa), s.void_ratio,
                         s.fines_content);
}

PeakRatioSlopes peak_ratio_slopes(const CriticalStateParams& p, const SoilState& s) {
  return peak_ratio_slopes(at_stress(p, s.mean_stress_Pa, s.deviatoric_stress_Pa), s.void_ratio,
                           s.fines_content);
}

double dilatancy(const CriticalStateAtStress& c, double m_pt) {
  const double eta = c.deviatoric_stress_Pa / c.mean_stress_Pa;
  return dilatancy_of(c.params, eta, c.dilatancy_factor, m_pt);
}

double dilatancy(const CriticalStateParams& p, double eta, double m_pt) {
  return dilatancy_of(p, eta, dilatancy_factor_of(p, eta), m_pt);
}

InvariantTangent invariant_tangent(const CriticalStateParams& p, const SoilState& s) {
  const ElasticModuli moduli = elastic_moduli(p, s);
  const StrengthRatios m = strength_ratios(p, s);
  const double eta = s.deviatoric_stress_Pa / s.mean_stress_Pa;
  const double d = dilatancy(p, eta, m.phase_transition);
  const double k = moduli.bulk_Pa;
  return {k, -k * d, eta * k, 3.0 * moduli.shear_Pa * (1.0 - eta / m.peak) - eta * k * d};
}

namespace {
// M_p / G_eta ln[(M_p - eta) / M_p] is minus the shear strain that mobilises eta (Eq 6.24
// integrated at fixed stiffness and strength).
ConstantStressTerms terms_of(const CriticalStateAtStress& c, double eta, double dilatancy_factor, double e,
                             double f_c) {
  const StrengthRatios m = strength_ratios(c, e, f_c);
  const ElasticModuli moduli = elastic_moduli(c, e);
  const double d = dilatancy_of(c.params, eta, dilatancy_factor, m.phase_transition);
  if (eta >= m.peak) return {-std::numeric_limits<double>::infinity(), moduli.bulk_Pa, d};
  const double g_eta = 3.0 * moduli.shear_Pa / c.mean_stress_Pa;
  return {m.peak / g_eta * std::log((m.peak - eta) / m.peak), moduli.bulk_Pa, d};
}
}  // namespace

ConstantStressTerms constant_stress_terms(const CriticalStateAtStress& c, double e, double f_c) {
  const double eta = c.deviatoric_stress_Pa / c.mean_stress_Pa;
  return terms_of(c, eta, dilatancy_factor_of(c.params, eta), e, f_c);
}

ConstantStressAtStress constant_stress_at(const CriticalStateParams& p, double mean_stress_Pa,
                                          double deviatoric_stress_Pa) {
  const double eta = deviatoric_stress_Pa / mean_stress_Pa;
  return {at_stress(p, mean_stress_Pa, deviatoric_stress_Pa), eta, dilatancy_factor_of(p, eta)};
}

ConstantStressTerms constant_stress_terms(const ConstantStressAtStress& c, double e, double f_c) {
  return terms_of(c.at, c.stress_ratio, c.dilatancy_factor, e, f_c);
}

StrainIncrement constant_stress_strain_increment(const CriticalStateAtStress& c, const ConstantStressTerms& before,
                                                 const ConstantStressTerms& after) {
  const double shear = -after.mobilised_shear + before.mobilised_shear;
  const double k_before = before.bulk_modulus_Pa, k_after = after.bulk_modulus_Pa;
  const double volumetric = -c.mean_stress_Pa / (k_after * k_after) * (k_after - k_before) + after.dilatancy * shear;
  return {volumetric, shear};
}

// Each state's terms at its own stresses (the contract has them equal; fem_ref's points do).
StrainIncrement constant_stress_strain_increment(const CriticalStateParams& p,
                                                 const SoilState& before, const SoilState& after) {
  const CriticalStateAtStress at_before = at_stress(p, before.mean_stress_Pa, before.deviatoric_stress_Pa);
  const CriticalStateAtStress at_after = at_stress(p, after.mean_stress_Pa, after.deviatoric_stress_Pa);
  return constant_stress_strain_increment(
      at_after, constant_stress_terms(at_before, before.void_ratio, before.fines_content),
      constant_stress_terms(at_after, after.void_ratio, after.fines_content));
}

}  // namespace suffusion
