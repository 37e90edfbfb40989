#include "suffusion/element_files/element_params_file.hpp"

#include <cmath>
#include <cstring>
#include <limits>

#include "suffusion/element_files/parameter_keys.hpp"
#include "suffusion/predictor/conventions.hpp"
#include "suffusion/predictor/parameter_tables.hpp"

namespace suffusion {

namespace config {
namespace {

constexpr double infinity = std::numeric_limits<double>::infinity();

Range positive() { return {0.0, infinity, false, true}; }
Range non_negative() { return {0.0, infinity, true, true}; }
Range any() { return {}; }

KeySpec real(const char* path, const char* unit, double to_si, double fallback, Range range,
             const char* doc) {
  return {path, ValueKind::real, unit, to_si, fallback, false, range, {}, doc};
}

// [standard error, 2.5 %, 97.5 %] of a fitted erosion parameter, in that key's units.
KeySpec uncertainty(const std::string& parameter) {
  return {"uncertainty." + parameter, ValueKind::real_list, "as erosion." + parameter, 1.0, {}, false, any(), {},
          "of a fitted erosion." + parameter + ": [standard error, bootstrap 2.5 %, 97.5 % percentiles]"};
}

std::vector<KeySpec> keys() {
  using K = ValueKind;
  std::vector<KeySpec> keys{
      {"kind", K::text, "-", 1.0, {}, true, {}, {"element_params"}, "parameter file kind"},
      {"name", K::name, "-", 1.0, {}, true, {}, {}, "name of the set, written into run files"},
      {"description", K::text, "-", 1.0, std::string(), false, {}, {}, "free text"},
      {"provenance.source", K::text, "-", 1.0, {}, true, {}, {}, "where the values come from"},
      {"provenance.fitted_to", K::text, "-", 1.0, std::string(), false, {}, {}, "data they were fitted to"},
      {"provenance.notes", K::text, "-", 1.0, std::string(), false, {}, {}, "readings and choices made"},
      {"units.time", K::text, "-", 1.0, {}, true, {}, {"s", "min"}, "time unit of lambda_e"},
      {"units.velocity", K::text, "-", 1.0, {}, true, {}, {"m/s", "cm/s"},
       "velocity unit of lambda_e, the onset steepness and v_fc"},
      {"units.mass_loss", K::text, "-", 1.0, {}, true, {}, {"fraction", "percent"}, "unit of m_0"},
  };
  for (const ErosionParameterEntry& p : erosion_parameters) keys.push_back(key_spec(p));
  keys.insert(keys.end(), {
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
  });
  for (const ErosionParameterEntry& p : erosion_parameters) {
    if (p.calibrated()) keys.push_back(uncertainty(std::strchr(p.key, '.') + 1));
  }
  for (const CriticalStateParameterEntry& p : critical_state_parameters) keys.push_back(key_spec(p));
  return keys;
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
  const FileUnits units{time, velocity, loss};
  const double velocity_exponent = t.real("erosion.a_e");
  for (const ErosionParameterEntry& p : erosion_parameters) {
    // Fixed-scale keys come in SI from the table; the others convert with the file's [units].
    f.erosion.*p.member =
        p.scale == FileScale::fixed ? t.real(p.key) : file_value_to_si(p, t.real(p.key), units, velocity_exponent);
  }
  for (const CriticalStateParameterEntry& p : critical_state_parameters) f.soil.*p.member = t.real(p.key);
  return f;
}

std::string erosion_tables(const ThesisErosionParams& p) {
  return "[units]\ntime = \"s\"\nvelocity = \"m/s\"\nmass_loss = \"fraction\"\n\n[erosion]\n" +
         config::toml_lines(erosion_parameters, p);
}

std::string critical_state_table(const CriticalStateParams& s) {
  return "[critical_state]\n" + config::toml_lines(critical_state_parameters, s);
}

}  // namespace suffusion
