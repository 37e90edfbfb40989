#include "suffusion/element_files/element_scene.hpp"

#include <algorithm>
#include <cmath>
#include <cctype>
#include <limits>

#include "suffusion/common/format.hpp"
#include "suffusion/common/output_bounds.hpp"
#include "suffusion/common/scene_binding.hpp"
#include "suffusion/element_files/parameter_keys.hpp"
#include "suffusion/predictor/conventions.hpp"
#include "suffusion/predictor/parameter_tables.hpp"

namespace suffusion {

namespace config {
namespace {

constexpr double infinity = std::numeric_limits<double>::infinity();

Range at_least(double min) { return {min, infinity, true, true}; }

std::vector<BoundKey<ElementScene>> make_element_keys() {
  using K = ValueKind;
  using namespace units;
  std::vector<BoundKey<ElementScene>> keys{
      {{"kind", K::text, "-", 1.0, {}, true, {}, {"element"}, "scene kind"}, by_hand},
      {{"name", K::name, "-", 1.0, {}, true, {}, {}, "scene name, written into run files"}, &ElementScene::name},
      {{"description", K::text, "-", 1.0, std::string(), false, {}, {}, "free text"}, &ElementScene::description},
      {{"seed", K::integer, "-", 1.0, std::int64_t{0}, false, closed(0, 2147483647.0), {},
        "random seed (the element model is deterministic; kept for provenance)"}, &ElementScene::seed},
      {{"parameters", K::text, "-", 1.0, std::string(), false, {}, {},
        "parameter file (kind = \"element_params\", e.g. configs/params/*.toml, relative to the "
        "working folder); empty: thesis Table 6.4, built in; `predict --params` overrides it"}, &ElementScene::parameters_file},

      {{"sample.solid_density", K::real, "kg/m^3", kilogram_per_cubic_metre, 2650.0, false,
        closed(1000.0, 5000.0), {}, "grain density rho_s"}, &ElementScene::solid_density_kg_m3},

      {{"permeability.law", K::text, "-", 1.0, std::string("fines_content"), false, {},
        {"fines_content", "porosity"},
        "fines_content: thesis Eq 6.16, k0 [1 - f_c (1 - phi)]^(3 m_k); "
        "porosity: thesis Eq 7.10, k0 phi^k1 / (1 - phi)^k2"}, by_hand},
      {{"permeability.k_ref", K::real, "m/s", metre_per_second, {}, false, left_open(0.0, 1.0), {},
        "coefficient of the law as printed (Eq 6.16: k = k_ref [1 - f_c (1 - phi)]^(3 m_k)); "
        "the initial conductivity is then k_ref times the bracket at the initial state"}, by_hand},
      {{"loading.schedule", K::text, "-", 1.0, std::string("chang-zhang"), false, {},
        {"chang-zhang", "steps", "constant"},
        "chang-zhang: the laboratory stages of thesis §6.4.1; steps: `times` and `gradients`; "
        "constant: `gradient` from t = 0"}, by_hand},
      {{"loading.gradient", K::real, "-", 1.0, {}, false, closed(0.0, 100.0), {},
        "hydraulic gradient i (schedule = constant only)"}, by_hand},
      {{"loading.times", K::real_list, "min", minute, {}, false, at_least(0.0), {},
        "start of each stage, strictly increasing (schedule = steps only)"}, by_hand},
      {{"loading.gradients", K::real_list, "-", 1.0, {}, false, closed(0.0, 100.0), {},
        "gradient each stage ramps to, one per time (schedule = steps only)"}, by_hand},
      {{"loading.stage_duration", K::real, "min", minute, 10.0, false, left_open(0.0, 1.0e4), {},
        "length of each stage (schedule = chang-zhang only)"}, by_hand},
      {{"loading.ramp_duration", K::real, "min", minute, 2.0, false, closed(0.0, 1.0e4), {},
        "each stage rises linearly to its level over this time (chang-zhang and steps)"}, by_hand},

      {{"events.onset_mass_loss", K::real, "-", 1.0, 0.01, false, open(0.0, 1.0), {},
        "erosion onset: this fraction of the fines eroded"}, &ElementScene::onset_mass_loss},
      {{"events.mass_loss", K::real, "-", 1.0, {}, false, open(0.0, 1.0), {},
        "alarm when the mass loss ratio reaches this fraction"}, by_hand},
      {{"events.axial_strain", K::real, "-", 1.0, {}, false, open(0.0, 1.0), {},
        "alarm when the axial strain reaches this value (compression positive)"}, by_hand},

      {{"output.end_time", K::real, "min", minute, 300.0, false, left_open(0.0, 1.0e6), {},
        "duration of the test"}, &ElementScene::end_time_s},
      {{"output.interval", K::real, "min", minute, 1.0, false, left_open(0.0, 1.0e6), {},
        "time between output rows"}, &ElementScene::output_interval_s},
      {{"output.file", K::text, "-", 1.0, std::string(), false, {}, {},
        "run file to write; empty: runs/<name>.h5"}, by_hand},
  };
  // Into ElementScene::element through the tables' members.
  for (const ElementParameterEntry& p : element_parameters) keys.push_back({key_spec(p), by_hand});
  for (const PermeabilityParameterEntry& p : permeability_parameters) keys.push_back({key_spec(p), by_hand});
  return keys;
}

const std::vector<BoundKey<ElementScene>>& element_keys() {
  static const std::vector<BoundKey<ElementScene>> keys = make_element_keys();
  return keys;
}

// A key that belongs to one choice of `selector` must not be set under another.
void only_with(const SceneTable& table, const std::string& key, const std::string& selector,
               const std::string& choice, std::vector<Diagnostic>& out) {
  if (table.given(key) && table.text(selector) != choice) {
    out.push_back(table.diagnose(key, "key '" + key + "' applies only when " + selector +
                                          " = \"" + choice + "\"; here " + selector + " = \"" +
                                          table.text(selector) + "\""));
  }
}

void require_with(const SceneTable& table, const std::string& key, const std::string& selector,
                  std::vector<Diagnostic>& out) {
  if (!table.given(key)) {
    out.push_back(table.diagnose(selector, "key '" + key + "' is required when " + selector +
                                               " = \"" + table.text(selector) + "\""));
  }
}

void check_steps(const SceneTable& table, std::vector<Diagnostic>& out) {
  require_with(table, "loading.times", "loading.schedule", out);
  require_with(table, "loading.gradients", "loading.schedule", out);
  if (!table.given("loading.times") || !table.given("loading.gradients")) return;
  const auto& times = table.reals("loading.times");
  const auto& gradients = table.reals("loading.gradients");
  if (times.empty()) {
    out.push_back(table.diagnose("loading.times", "key 'loading.times' is empty; give at least "
                                                  "one stage start"));
  }
  if (times.size() != gradients.size()) {
    out.push_back(table.diagnose(
        "loading.gradients", "key 'loading.gradients' has " + std::to_string(gradients.size()) +
                                 " values but 'loading.times' has " +
                                 std::to_string(times.size()) + "; give one gradient per time"));
  }
  const double ramp_s = table.real("loading.ramp_duration");
  for (std::size_t k = 1; k < times.size(); ++k) {
    const std::string at = "loading.times[" + std::to_string(k) + "] = " +
                           format_number(times[k] / units::minute) + " min";
    const std::string before = format_number(times[k - 1] / units::minute) + " min";
    if (times[k] <= times[k - 1]) {
      out.push_back(table.diagnose("loading.times",
                                   "key '" + at + "' does not come after the stage before it (" +
                                       before + "); times must increase strictly"));
    } else if (times[k] - times[k - 1] <= ramp_s) {
      out.push_back(table.diagnose(
          "loading.times", "key '" + at + "' starts before the ramp of the stage at " + before +
                               " ends; stages must be longer than loading.ramp_duration = " +
                               format_number(ramp_s / units::minute) + " min"));
    }
  }
}

void check_element(const SceneTable& table, std::vector<Diagnostic>& out) {
  const std::string law = "permeability.law";
  only_with(table, "permeability.m_k", law, "fines_content", out);
  only_with(table, "permeability.k1", law, "porosity", out);
  only_with(table, "permeability.k2", law, "porosity", out);
  if (table.given("permeability.k0") && table.given("permeability.k_ref")) {
    out.push_back(table.diagnose("permeability.k_ref",
                                 "keys 'permeability.k0' and 'permeability.k_ref' both set; "
                                 "accepted: one of them (k0 the initial conductivity, k_ref the "
                                 "coefficient of the printed law)"));
  }

  const std::string schedule = "loading.schedule";
  only_with(table, "loading.gradient", schedule, "constant", out);
  only_with(table, "loading.times", schedule, "steps", out);
  only_with(table, "loading.gradients", schedule, "steps", out);
  only_with(table, "loading.stage_duration", schedule, "chang-zhang", out);
  if (table.given("loading.ramp_duration") && table.text(schedule) == "constant") {
    out.push_back(table.diagnose("loading.ramp_duration",
                                 "key 'loading.ramp_duration' does not apply when "
                                 "loading.schedule = \"constant\""));
  }
  const std::string& kind = table.text(schedule);
  if (kind == "constant") require_with(table, "loading.gradient", schedule, out);
  if (kind == "steps") check_steps(table, out);
  if (kind == "chang-zhang" &&
      table.real("loading.ramp_duration") >= table.real("loading.stage_duration")) {
    out.push_back(table.diagnose(
        "loading.ramp_duration",
        "key 'loading.ramp_duration' = " +
            format_number(table.real("loading.ramp_duration") / units::minute) +
            " min must be shorter than loading.stage_duration = " +
            format_number(table.real("loading.stage_duration") / units::minute) + " min"));
  }
  if (table.real("output.interval") > table.real("output.end_time")) {
    out.push_back(table.diagnose(
        "output.interval", "key 'output.interval' = " +
                               format_number(table.real("output.interval") / units::minute) +
                               " min is longer than output.end_time = " +
                               format_number(table.real("output.end_time") / units::minute) +
                               " min; accepted: output.interval <= output.end_time"));
  }
  check_series_rows(table, "output.interval",
                    std::floor(table.real("output.end_time") / table.real("output.interval")) + 1.0,
                    "output.end_time / output.interval + 1", out);
}

}  // namespace

const SceneSchema& element_schema() {
  static const SceneSchema schema{
      "element",
      "Triaxial suffusion test on one soil element at constant effective stresses under a "
      "hydraulic-gradient schedule (thesis Ch. 6.3-6.4).",
      key_specs(element_keys()), check_element};
  return schema;
}

}  // namespace config

ElementScene make_element_scene(const config::SceneTable& table) {
  ElementScene scene;
  config::fill_members(table, config::element_keys(), scene);
  for (const ElementParameterEntry& p : element_parameters) scene.element.*p.member = table.real(p.key);
  for (const PermeabilityParameterEntry& p : permeability_parameters) {
    scene.element.permeability.*p.member = table.real(p.key);
  }
  scene.element.permeability.law = table.text("permeability.law") == "porosity"
                               ? PermeabilityLaw::porosity
                               : PermeabilityLaw::fines_content;
  if (table.given("permeability.k_ref")) {
    const double porosity0 = scene.element.initial_void_ratio / (1.0 + scene.element.initial_void_ratio);
    scene.element.permeability.initial_m_s =
        table.real("permeability.k_ref") *
        printed_law_factor(scene.element.permeability, porosity0, scene.element.initial_fines_content);
  }
  scene.alarm_mass_loss = table.given("events.mass_loss") ? table.real("events.mass_loss") : NAN;
  scene.alarm_axial_strain = table.given("events.axial_strain") ? table.real("events.axial_strain") : NAN;

  const std::string& schedule = table.text("loading.schedule");
  const double ramp_s = table.real("loading.ramp_duration");
  if (schedule == "constant") {
    scene.gradient = GradientSchedule::constant(table.real("loading.gradient"));
  } else if (schedule == "steps") {
    scene.gradient = GradientSchedule::from_stages(table.reals("loading.times"),
                                                   table.reals("loading.gradients"), ramp_s);
  } else {
    scene.gradient = GradientSchedule::chang_zhang(table.real("loading.stage_duration"), ramp_s,
                                                   scene.end_time_s);
  }
  scene.scene_toml = table.text();
  scene.run_file = table.text("output.file").empty() ? "runs/" + scene.name + ".h5"
                                                     : table.text("output.file");
  return scene;
}

}  // namespace suffusion
