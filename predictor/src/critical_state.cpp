#include "suffusion/predictor/critical_state.hpp"

#include <cmath>
#include <limits>

namespace suffusion {

CriticalStateParams thesis_table_6_4_critical_state() {
  constexpr double pi = 3.141592653589793238462643383279502884;
  CriticalStateParams p;
  p.bulk_modulus_ref_Pa = 50.0e6;
  p.shear_modulus_ref_Pa = 16.7e6;
  p.elastic_exponent = 0.95;
  p.peak_interlocking = 1.0;
  p.dilatancy_interlocking = 1.0;
  p.dilatancy_magnitude = 0.35;
  p.dilatancy_rate = 18.0;
  p.critical_friction_angle = 40.5 * pi / 180.0;
  p.coarse_critical_void_ratio = 0.776;
  p.fine_critical_void_ratio = 0.87;
  p.csl_slope = 0.03;
  p.csl_exponent = 0.45;
  p.fines_filling = 0.751;
  p.size_ratio_exponent = 0.474;
  // Not in Table 6.4; see docs/critical-state-model.md.
  p.transition_sharpness = 20.0;
  p.threshold_fines_content = 0.30;
  p.size_ratio = 12.5;
  return p;
}

ParameterCheck check(const CriticalStateParams& p) {
  if (auto e = require_positive("critical_state.bulk_modulus_ref_Pa", p.bulk_modulus_ref_Pa)) return e;
  if (auto e = require_positive("critical_state.shear_modulus_ref_Pa", p.shear_modulus_ref_Pa)) return e;
  if (auto e = require_non_negative("critical_state.elastic_exponent", p.elastic_exponent)) return e;
  if (auto e = require_non_negative("critical_state.peak_interlocking", p.peak_interlocking)) return e;
  if (auto e = require_non_negative("critical_state.dilatancy_interlocking", p.dilatancy_interlocking)) {
    return e;
  }
  if (auto e = require_non_negative("critical_state.dilatancy_magnitude", p.dilatancy_magnitude)) return e;
  if (auto e = require_non_negative("critical_state.dilatancy_rate", p.dilatancy_rate)) return e;
  if (!(p.critical_friction_angle > 0.0 && p.critical_friction_angle < 1.5707963267948966)) {
    return ParameterProblem{"critical_state.critical_friction_angle", p.critical_friction_angle,
                            "0 < phi_c < pi/2 rad"};
  }
  if (auto e = require_positive("critical_state.coarse_critical_void_ratio", p.coarse_critical_void_ratio)) {
    return e;
  }
  if (auto e = require_positive("critical_state.fine_critical_void_ratio", p.fine_critical_void_ratio)) {
    return e;
  }
  if (auto e = require_non_negative("critical_state.csl_slope", p.csl_slope)) return e;
  if (auto e = require_non_negative("critical_state.csl_exponent", p.csl_exponent)) return e;
  if (auto e = require_finite("critical_state.fines_filling", p.fines_filling)) return e;
  if (auto e = require_finite("critical_state.size_ratio_exponent", p.size_ratio_exponent)) return e;
  if (auto e = require_non_negative("critical_state.transition_sharpness", p.transition_sharpness)) return e;
  if (auto e = require_fraction_below_one("critical_state.threshold_fines_content",
                                          p.threshold_fines_content)) {
    return e;
  }
  return require_positive("critical_state.size_ratio", p.size_ratio);
}

ParameterCheck check(const SoilState& s) {
  // 2.97 bounds the void ratios for which Eqs 6.31-6.32 give a stiffness that falls with e.
  if (!(s.void_ratio > 0.0 && s.void_ratio < 2.97)) {
    return ParameterProblem{"void_ratio", s.void_ratio, "0 < e < 2.97"};
  }
  if (auto e = require_fraction_below_one("fines_content", s.fines_content)) return e;
  if (auto e = require_positive("mean_stress_Pa", s.mean_stress_Pa)) return e;
  return require_non_negative("deviatoric_stress_Pa", s.deviatoric_stress_Pa);
}

ElasticModuli elastic_moduli(const CriticalStateParams& p, const SoilState& s) {
  const double e = s.void_ratio;
  const double factor = (2.97 - e) * (2.97 - e) / (1.0 + e) *
                        std::pow(s.mean_stress_Pa / atmospheric_pressure_Pa, p.elastic_exponent);
  return {p.bulk_modulus_ref_Pa * factor, p.shear_modulus_ref_Pa * factor};
}

double critical_void_ratio_reference(const CriticalStateParams& p, double f_c) {
  const double t = std::tanh(p.transition_sharpness * (f_c - p.threshold_fines_content));
  const double coarse = p.coarse_critical_void_ratio * (1.0 - f_c) + p.fines_filling * f_c;
  const double fine = p.fine_critical_void_ratio *
                      (f_c + (1.0 - f_c) / std::pow(p.size_ratio, p.size_ratio_exponent));
  return coarse * 0.5 * (1.0 - t) + fine * 0.5 * (1.0 + t);
}

double critical_void_ratio(const CriticalStateParams& p, const SoilState& s) {
  return critical_void_ratio_reference(p, s.fines_content) -
         p.csl_slope * std::pow(s.mean_stress_Pa / atmospheric_pressure_Pa, p.csl_exponent);
}

double stress_ratio_from_friction_angle(double angle_rad) {
  const double s = std::sin(angle_rad);
  return 6.0 * s / (3.0 - s);
}

StrengthRatios strength_ratios(const CriticalStateParams& p, const SoilState& s) {
  const double density = critical_void_ratio(p, s) / s.void_ratio;  // e_c / e > 1: dense
  const double tan_c = std::tan(p.critical_friction_angle);
  const double peak = std::atan(std::pow(density, p.peak_interlocking) * tan_c);
  const double transition = std::atan(std::pow(1.0 / density, p.dilatancy_interlocking) * tan_c);
  return {stress_ratio_from_friction_angle(peak), stress_ratio_from_friction_angle(transition)};
}

double dilatancy(const CriticalStateParams& p, double eta, double m_pt) {
  return p.dilatancy_magnitude * (m_pt - eta) * (1.0 - std::exp(-p.dilatancy_rate * eta));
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
// M_p / G_eta ln[(M_p - eta) / M_p]: minus the shear strain that mobilises eta (Eq 6.24
// integrated at fixed stiffness and strength).
double mobilised_shear_term(const CriticalStateParams& p, const SoilState& s) {
  const double eta = s.deviatoric_stress_Pa / s.mean_stress_Pa;
  const double m_p = strength_ratios(p, s).peak;
  if (eta >= m_p) return -std::numeric_limits<double>::infinity();
  const double g_eta = 3.0 * elastic_moduli(p, s).shear_Pa / s.mean_stress_Pa;
  return m_p / g_eta * std::log((m_p - eta) / m_p);
}
}  // namespace

StrainIncrement constant_stress_strain_increment(const CriticalStateParams& p,
                                                 const SoilState& before, const SoilState& after) {
  const double shear = -mobilised_shear_term(p, after) + mobilised_shear_term(p, before);
  const double k_before = elastic_moduli(p, before).bulk_Pa;
  const double k_after = elastic_moduli(p, after).bulk_Pa;
  const double eta = after.deviatoric_stress_Pa / after.mean_stress_Pa;
  const double d = dilatancy(p, eta, strength_ratios(p, after).phase_transition);
  const double volumetric =
      -after.mean_stress_Pa / (k_after * k_after) * (k_after - k_before) + d * shear;
  return {volumetric, shear};
}

}  // namespace suffusion
