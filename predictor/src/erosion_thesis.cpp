#include "suffusion/predictor/erosion_thesis.hpp"

#include <cmath>

#include "suffusion/predictor/parameter_tables.hpp"
#include "power_law.hpp"
#include "suffusion/predictor/conventions.hpp"

namespace suffusion {

namespace {

using detail::Power;
using detail::power;

// 1 / (1 + exp(-x)) without overflow for large |x|.
double logistic(double x) {
  if (x >= 0.0) return 1.0 / (1.0 + std::exp(-x));
  const double e = std::exp(x);
  return e / (1.0 + e);
}

// x ln x -> 0 as x -> 0, which is the limit every parameter derivative below needs.
double times_log(double factor, double x) { return factor == 0.0 ? 0.0 : factor * std::log(x); }

struct Terms {
  Power velocity;   // v_f^a_e
  double stress;    // (p'/p_ref)^b_e
  double rate;      // k
  Power ratio;      // (eta/M_p)^c_e
  double onset;     // g(v_f)
  double final;     // m_inf
  bool capped;      // Eq 6.2 exceeds 1 and m_inf = 1
};

Terms terms(const ThesisErosionAtStress& at, double v, double peak) {
  const ThesisErosionParams& p = at.params;
  Terms t{};
  t.velocity = power(v, p.velocity_exponent);
  t.stress = at.stress_factor;
  t.rate = p.rate_coefficient * t.velocity.value * t.stress;
  t.ratio = power(at.stress_ratio / peak, p.stress_ratio_exponent);
  t.onset = logistic(p.onset_steepness_s_m * (v - p.critical_velocity_m_s));
  const double final = at.stress_term * std::exp(p.stress_ratio_coefficient * t.ratio.value) * t.onset;
  t.capped = final > 1.0;
  t.final = t.capped ? 1.0 : final;
  return t;
}

Terms terms(const ThesisErosionParams& p, const ErosionConditions& c) {
  return terms(at_stress(p, c.mean_stress_Pa, c.stress_ratio), c.seepage_velocity_m_s, c.peak_stress_ratio);
}

}  // namespace

ParameterCheck check(const ThesisErosionParams& p) { return check_against(erosion_parameters, p); }

ParameterCheck check(const ErosionConditions& c) {
  if (auto e = require_non_negative("seepage_velocity_m_s", c.seepage_velocity_m_s)) return e;
  if (auto e = require_positive("mean_stress_Pa", c.mean_stress_Pa)) return e;
  if (auto e = require_non_negative("stress_ratio", c.stress_ratio)) return e;
  return require_positive("peak_stress_ratio", c.peak_stress_ratio);
}

ThesisErosionAtStress at_stress(const ThesisErosionParams& p, double mean_stress_Pa, double stress_ratio) {
  const double relative = mean_stress_Pa / p.reference_stress_Pa;
  return {p, mean_stress_Pa, stress_ratio, std::pow(relative, p.stress_exponent),
          p.max_final_loss * std::exp(p.stress_coefficient * relative)};
}

double rate_constant(const ThesisErosionAtStress& at, double v) {
  // The rate alone (Terms would also evaluate m_inf): the integrators ask for it every step.
  return at.params.rate_coefficient * power(v, at.params.velocity_exponent).value * at.stress_factor;
}

double final_mass_loss(const ThesisErosionAtStress& at, double v, double peak) { return terms(at, v, peak).final; }

double mass_loss_rate(const ThesisErosionAtStress& at, double v, double peak, double mass_loss) {
  const Terms t = terms(at, v, peak);
  return t.rate * (t.final - mass_loss);
}

double rate_constant(const ThesisErosionParams& params, const ErosionConditions& conditions) {
  return rate_constant(at_stress(params, conditions.mean_stress_Pa, conditions.stress_ratio),
                       conditions.seepage_velocity_m_s);
}

double final_mass_loss(const ThesisErosionParams& params, const ErosionConditions& conditions) {
  return terms(params, conditions).final;
}

double mass_loss_rate(const ThesisErosionParams& params, const ErosionConditions& conditions,
                      double mass_loss) {
  const Terms t = terms(params, conditions);
  return t.rate * (t.final - mass_loss);
}

double volume_exchange_rate(const ThesisErosionParams& params,
                            const ErosionConditions& conditions, double mass_loss,
                            double initial_fines_content) {
  return initial_fines_content * mass_loss_rate(params, conditions, mass_loss);
}

double advance_mass_loss(const ThesisErosionParams& params, const ErosionConditions& conditions,
                         double mass_loss, double dt_s) {
  const Terms t = terms(params, conditions);
  return t.final - (t.final - mass_loss) * std::exp(-t.rate * dt_s);
}

ThesisErosionRateDerivatives mass_loss_rate_derivatives(const ThesisErosionParams& p,
                                                        const ErosionConditions& c,
                                                        double mass_loss) {
  const Terms t = terms(p, c);
  const double remaining = t.final - mass_loss;
  const double rate = t.rate * remaining;
  // k m_inf, the factor of every derivative through m_inf; zero where m_inf is capped at 1.
  const double k_final = t.capped ? 0.0 : t.rate * t.final;
  const double pr = p.reference_stress_Pa;
  const double ratio = c.stress_ratio / c.peak_stress_ratio;
  const double onset_slope = 1.0 - t.onset;  // d ln g / d(s (v - v_fc))
  const double dv = c.seepage_velocity_m_s - p.critical_velocity_m_s;

  ThesisErosionRateDerivatives d;
  d.mass_loss = -t.rate;
  // k depends on v through v^a, m_inf through g: d ln g / dv = s (1 - g).
  const double dk_dv = p.rate_coefficient * t.velocity.derivative * t.stress;
  d.seepage_velocity = dk_dv * remaining + k_final * p.onset_steepness_s_m * onset_slope;
  d.mean_stress = p.stress_exponent * t.rate / c.mean_stress_Pa * remaining +
                  k_final * p.stress_coefficient / pr;
  const double k_dfinal_dratio = k_final * p.stress_ratio_coefficient * t.ratio.derivative;
  d.stress_ratio = k_dfinal_dratio / c.peak_stress_ratio;
  d.peak_stress_ratio = -k_dfinal_dratio * ratio / c.peak_stress_ratio;

  ThesisErosionParams& g = d.parameters;
  g.rate_coefficient = t.rate * remaining / p.rate_coefficient;
  g.velocity_exponent = times_log(rate, c.seepage_velocity_m_s);
  g.stress_exponent = times_log(rate, c.mean_stress_Pa / pr);
  g.reference_stress_Pa = -p.stress_exponent * t.rate / pr * remaining -
                          k_final * p.stress_coefficient * c.mean_stress_Pa / (pr * pr);
  g.max_final_loss = k_final / p.max_final_loss;
  g.stress_coefficient = k_final * c.mean_stress_Pa / pr;
  g.stress_ratio_coefficient = k_final * t.ratio.value;
  g.stress_ratio_exponent = times_log(k_final * p.stress_ratio_coefficient * t.ratio.value, ratio);
  g.onset_steepness_s_m = k_final * dv * onset_slope;
  g.critical_velocity_m_s = -k_final * p.onset_steepness_s_m * onset_slope;
  return d;
}

ThesisErosionParams thesis_table_6_3_cfd_dem() {
  using namespace units;
  ThesisErosionParams p;
  p.rate_coefficient = 178.5;  // s^-1 (m/s)^-0.75
  p.velocity_exponent = 0.75;
  p.stress_exponent = 0.2;
  p.reference_stress_Pa = 50.0 * kilopascal;
  p.max_final_loss = 18.7 * percent;
  p.stress_coefficient = -0.15;
  p.stress_ratio_coefficient = 0.4;
  p.stress_ratio_exponent = 1.0;
  p.onset_steepness_s_m = 8.3 / centimetre_per_second;
  p.critical_velocity_m_s = 0.8 * centimetre_per_second;
  return p;
}

ThesisErosionParams thesis_table_6_4_laboratory() {
  using namespace units;
  ThesisErosionParams p;
  p.velocity_exponent = 0.87;
  // 1 per minute per (cm/s)^a_e: k = (1/min) (v/(cm/s))^a_e = (1/min) (cm/s)^-a_e v^a_e.
  p.rate_coefficient = 1.0 / minute * std::pow(centimetre_per_second, -p.velocity_exponent);
  p.stress_exponent = -1.5;
  p.reference_stress_Pa = 50.0 * kilopascal;
  p.max_final_loss = 3.84;
  p.stress_coefficient = -0.05;
  p.stress_ratio_coefficient = 0.7;
  p.stress_ratio_exponent = 8.0;
  p.onset_steepness_s_m = 0.4 / centimetre_per_second;
  p.critical_velocity_m_s = 4.2 * centimetre_per_second;
  return p;
}

}  // namespace suffusion
