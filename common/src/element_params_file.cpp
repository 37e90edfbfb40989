#include "suffusion/common/element_params_file.hpp"

#include <cmath>
#include <limits>

#include "suffusion/predictor/conventions.hpp"

namespace suffusion {

namespace config {
namespace {

constexpr double infinity = std::numeric_limits<double>::infinity();
constexpr double degree = 3.141592653589793238462643383279502884 / 180.0;  // rad

Range positive() { return {0.0, infinity, false, true}; }
Range non_negative() { return {0.0, infinity, true, true}; }
Range any() { return {}; }
Range fraction() { return {0.0, 1.0, true, false}; }

KeySpec real(const char* path, const char* unit, double to_si, double fallback, Range range,
             const char* doc) {
  return {path, ValueKind::real, unit, to_si, fallback, false, range, {}, doc};
}
KeySpec required_real(const char* path, const char* unit, Range range, const char* doc) {
  return {path, ValueKind::real, unit, 1.0, {}, true, range, {}, doc};
}

// [standard error, 2.5 %, 97.5 %] of a fitted erosion parameter, in that key's units.
KeySpec uncertainty(const std::string& parameter) {
  return {"uncertainty." + parameter, ValueKind::real_list, "as erosion." + parameter, 1.0, {}, false, any(), {},
          "of a fitted erosion." + parameter + ": [standard error, bootstrap 2.5 %, 97.5 % percentiles]"};
}

std::vector<KeySpec> keys() {
  using K = ValueKind;
  const CriticalStateParams t = thesis_table_6_4_critical_state();
  return {
      {"kind", K::text, "-", 1.0, {}, true, {}, {"element_params"}, "parameter file kind"},
      {"name", K::text, "-", 1.0, {}, true, {}, {}, "name of the set, written into run files"},
      {"description", K::text, "-", 1.0, std::string(), false, {}, {}, "free text"},
      {"provenance.source", K::text, "-", 1.0, {}, true, {}, {}, "where the values come from"},
      {"provenance.fitted_to", K::text, "-", 1.0, std::string(), false, {}, {}, "data they were fitted to"},
      {"provenance.notes", K::text, "-", 1.0, std::string(), false, {}, {}, "readings and choices made"},
      {"units.time", K::text, "-", 1.0, {}, true, {}, {"s", "min"}, "time unit of lambda_e"},
      {"units.velocity", K::text, "-", 1.0, {}, true, {}, {"m/s", "cm/s"},
       "velocity unit of lambda_e, the onset steepness and v_fc"},
      {"units.mass_loss", K::text, "-", 1.0, {}, true, {}, {"fraction", "percent"}, "unit of m_0"},
      required_real("erosion.lambda_e", "[time]^-1 [velocity]^-a_e", positive(), "rate coefficient, Eq 6.1"),
      required_real("erosion.a_e", "-", non_negative(), "velocity exponent, Eq 6.1"),
      required_real("erosion.b_e", "-", any(), "stress exponent, Eq 6.1"),
      {"erosion.p_ref", K::real, "kPa", units::kilopascal, {}, true, positive(), {}, "reference stress, Eq 6.1"},
      required_real("erosion.m_0", "[mass_loss]", positive(), "final-loss ceiling, Eq 6.2"),
      required_real("erosion.L_1", "-", any(), "mean-stress coefficient, Eq 6.2"),
      required_real("erosion.L_2", "-", any(), "stress-ratio coefficient, Eq 6.2"),
      required_real("erosion.c_e", "-", non_negative(), "stress-ratio exponent, Eq 6.2"),
      required_real("erosion.onset_steepness", "[velocity]^-1", positive(),
                    "s > 0 of 1 + exp(-s (v_f - v_fc)), Eq 6.2 (m_inf rises with v_f)"),
      required_real("erosion.v_fc", "[velocity]", non_negative(), "critical seepage velocity, Eq 6.2"),
      {"fit.method", K::text, "-", 1.0, std::string(), false, {}, {"staged", "joint", "critical_state"},
       "a fitted set: staged (Eq 6.2 to the final losses, then Eq 6.1; thesis §6.2.3) or joint; "
       "critical_state: the critical-state model fitted to drained triaxial runs (its errors in "
       "provenance.notes), the erosion law kept from a base set"},
      {"fit.created_utc", K::text, "-", 1.0, std::string(), false, {}, {}, "when the fit ran (ISO 8601, UTC)"},
      {"fit.git_describe", K::text, "-", 1.0, std::string(), false, {}, {}, "the source that fitted it"},
      {"fit.cases_fitted", K::integer, "-", 1.0, std::int64_t{0}, false, {0.0, infinity, true, true}, {},
       "run files fitted"},
      {"fit.cases_held_out", K::integer, "-", 1.0, std::int64_t{0}, false, {0.0, infinity, true, true}, {},
       "run files held out and scored after the fit"},
      real("fit.rms_fitted", "[mass_loss]", 1.0, 0.0, non_negative(), "rms error of the fitted runs' mass-loss curves"),
      {"fit.rms_held_out", K::real, "[mass_loss]", 1.0, {}, false, non_negative(), {},
       "rms error of the held-out runs' mass-loss curves"},
      {"fit.rms_cross_validation", K::real, "[mass_loss]", 1.0, {}, false, non_negative(), {},
       "rms error of each scene when the fit leaves it out (leave-one-scene-out), pooled"},
      {"fit.r2_fitted", K::real, "-", 1.0, {}, false, any(), {}, "R^2 of the fitted runs' mass-loss curves"},
      {"fit.r2_held_out", K::real, "-", 1.0, {}, false, any(), {}, "R^2 of the held-out runs' mass-loss curves"},
      {"fit.peak_stress_ratio", K::real, "-", 1.0, {}, false, positive(), {},
       "M_p of Eq 6.2 the set was fitted with (the soil's peak stress ratio); use it with the same"},
      {"fit.bootstrap_resamples", K::integer, "-", 1.0, std::int64_t{0}, false, {0.0, infinity, true, true}, {},
       "bootstrap resamples over scenes behind the [uncertainty] intervals"},
      {"fit.seed", K::integer, "-", 1.0, std::int64_t{0}, false, {0.0, infinity, true, true}, {},
       "seed of the first global search and of the bootstrap (the fit is reproducible with it)"},
      {"fit.global_starts", K::integer, "-", 1.0, std::int64_t{0}, false, {1.0, infinity, true, true}, {},
       "global searches of the erosion law (seeds seed, seed + 1, ...), the lowest sum of squares kept"},
      uncertainty("lambda_e"), uncertainty("a_e"), uncertainty("b_e"), uncertainty("m_0"), uncertainty("L_1"),
      uncertainty("L_2"), uncertainty("c_e"), uncertainty("onset_steepness"), uncertainty("v_fc"),
      real("critical_state.K_0", "MPa", 1e6, t.bulk_modulus_ref_Pa / 1e6, positive(), "bulk modulus reference, Eq 6.32"),
      real("critical_state.G_0", "MPa", 1e6, t.shear_modulus_ref_Pa / 1e6, positive(), "shear modulus reference, Eq 6.31"),
      real("critical_state.n", "-", 1.0, t.elastic_exponent, non_negative(), "elastic exponent, Eqs 6.31-6.32"),
      real("critical_state.n_p", "-", 1.0, t.peak_interlocking, non_negative(), "peak interlocking, Eq 6.34"),
      real("critical_state.n_d", "-", 1.0, t.dilatancy_interlocking, non_negative(), "phase-transformation interlocking, Eq 6.35"),
      real("critical_state.A_d", "-", 1.0, t.dilatancy_magnitude, non_negative(), "dilatancy magnitude, Eq 6.38"),
      real("critical_state.d", "-", 1.0, t.dilatancy_rate, non_negative(), "dilatancy rate, Eq 6.38"),
      real("critical_state.phi_c", "deg", degree, t.critical_friction_angle / degree, {0.0, 90.0, false, false},
           "critical friction angle"),
      real("critical_state.e_hc_cr0", "-", 1.0, t.coarse_critical_void_ratio, positive(), "critical void ratio, pure coarse, Eq 6.40"),
      real("critical_state.e_hf_cr0", "-", 1.0, t.fine_critical_void_ratio, positive(), "critical void ratio, pure fines, Eq 6.40"),
      real("critical_state.lambda", "-", 1.0, t.csl_slope, non_negative(), "CSL slope, Eq 6.33"),
      real("critical_state.xi", "-", 1.0, t.csl_exponent, non_negative(), "CSL exponent, Eq 6.33"),
      real("critical_state.a", "-", 1.0, t.fines_filling, any(), "fines filling coefficient, Eq 6.40"),
      real("critical_state.m", "-", 1.0, t.size_ratio_exponent, any(), "size-ratio exponent, Eq 6.40"),
      real("critical_state.zeta", "-", 1.0, t.transition_sharpness, non_negative(), "transition sharpness, Eq 6.40"),
      real("critical_state.f_th", "-", 1.0, t.threshold_fines_content, fraction(), "threshold fines content, Eq 6.40"),
      real("critical_state.R_d", "-", 1.0, t.size_ratio, positive(), "coarse / fine mean size ratio, Eq 6.40"),
  };
}

}  // namespace

const SceneSchema& element_params_schema() {
  static const SceneSchema schema{
      "element_params",
      "Parameters of the element model: the erosion law (thesis Eqs 6.1, 6.2) in the units of "
      "its fit, and the critical-state model (Eqs 6.31-6.40; defaults: thesis Table 6.4 with "
      "the documented choices for zeta, f_th, R_d).",
      keys(), {}};
  return schema;
}

}  // namespace config

ElementParamsFile make_element_params(const config::SceneTable& t) {
  const double time = t.text("units.time") == "min" ? units::minute : units::second;
  const double velocity =
      t.text("units.velocity") == "cm/s" ? units::centimetre_per_second : units::metre_per_second;
  const double loss = t.text("units.mass_loss") == "percent" ? units::percent : 1.0;
  ElementParamsFile f;
  f.name = t.text("name");
  f.source = t.text("provenance.source");
  ThesisErosionParams& e = f.erosion;
  e.velocity_exponent = t.real("erosion.a_e");
  e.rate_coefficient = t.real("erosion.lambda_e") / time * std::pow(velocity, -e.velocity_exponent);
  e.stress_exponent = t.real("erosion.b_e");
  e.reference_stress_Pa = t.real("erosion.p_ref");
  e.max_final_loss = t.real("erosion.m_0") * loss;
  e.stress_coefficient = t.real("erosion.L_1");
  e.stress_ratio_coefficient = t.real("erosion.L_2");
  e.stress_ratio_exponent = t.real("erosion.c_e");
  e.onset_steepness_s_m = t.real("erosion.onset_steepness") / velocity;
  e.critical_velocity_m_s = t.real("erosion.v_fc") * velocity;
  CriticalStateParams& s = f.soil;
  s.bulk_modulus_ref_Pa = t.real("critical_state.K_0");
  s.shear_modulus_ref_Pa = t.real("critical_state.G_0");
  s.elastic_exponent = t.real("critical_state.n");
  s.peak_interlocking = t.real("critical_state.n_p");
  s.dilatancy_interlocking = t.real("critical_state.n_d");
  s.dilatancy_magnitude = t.real("critical_state.A_d");
  s.dilatancy_rate = t.real("critical_state.d");
  s.critical_friction_angle = t.real("critical_state.phi_c");
  s.coarse_critical_void_ratio = t.real("critical_state.e_hc_cr0");
  s.fine_critical_void_ratio = t.real("critical_state.e_hf_cr0");
  s.csl_slope = t.real("critical_state.lambda");
  s.csl_exponent = t.real("critical_state.xi");
  s.fines_filling = t.real("critical_state.a");
  s.size_ratio_exponent = t.real("critical_state.m");
  s.transition_sharpness = t.real("critical_state.zeta");
  s.threshold_fines_content = t.real("critical_state.f_th");
  s.size_ratio = t.real("critical_state.R_d");
  return f;
}

}  // namespace suffusion
