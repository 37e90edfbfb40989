#include "suffusion/fem/fem_scene.hpp"

#include <algorithm>
#include <limits>
#include <sstream>

#include "suffusion/common/bad_input.hpp"
#include "suffusion/common/format.hpp"
#include "suffusion/common/scene_binding.hpp"
#include "suffusion/element_files/head_history.hpp"
#include "suffusion/element_files/parameter_keys.hpp"
#include "suffusion/predictor/conventions.hpp"
#include "suffusion/predictor/parameter_tables.hpp"

namespace suffusion {

namespace config {
namespace {

constexpr const char* default_watch_names = "crest slope_crest slope_toe seepage_point";
constexpr std::size_t max_watched_points = 64;

std::vector<std::string> split_names(const std::string& text) {
  std::vector<std::string> names;
  std::istringstream in(text);
  for (std::string name; in >> name;) names.push_back(name);
  return names;
}

// The head history of a table's keys: seepage.history_file, the history lists or the constant
// seepage.head_drop. The first problem is thrown as BadInput naming the key, or the file, line
// and value.
PiecewiseLinear head_history(const SceneTable& table) {
  if (table.text("seepage.history_file").empty() && table.reals("seepage.history_times").empty() &&
      table.reals("seepage.history_heads").empty()) {
    return {{0.0}, {table.real("seepage.head_drop")}};
  }
  return table_head_history(table, "seepage.history_file", "seepage.history_times", "seepage.history_heads");
}

void check_head_history(const SceneTable& table, std::vector<Diagnostic>& out) {
  const bool lists = !table.reals("seepage.history_times").empty() || !table.reals("seepage.history_heads").empty();
  const bool file = !table.text("seepage.history_file").empty();
  if (lists && file) {
    out.push_back(table.diagnose("seepage.history_file", "keys 'seepage.history_file' and 'seepage.history_times' "
                                                         "both give a head history; accepted: one of them"));
    return;
  }
  if ((lists || file) && table.given("seepage.head_drop")) {
    out.push_back(table.diagnose("seepage.head_drop", "key 'seepage.head_drop' and a head history are both given; "
                                                      "accepted: one of them"));
    return;
  }
  try {
    head_history(table);
  } catch (const BadInput& e) {
    out.push_back(table.diagnose(file ? "seepage.history_file" : "seepage.history_times", e.what()));
  }
}

void check_watched_points(const SceneTable& table, std::vector<Diagnostic>& out) {
  const std::vector<std::string> names = split_names(table.text("output.watch_names"));
  const std::size_t xs = table.reals("output.watch_x").size(), ys = table.reals("output.watch_y").size();
  if (names.empty() || names.size() > max_watched_points) {
    out.push_back(table.diagnose("output.watch_names", "key 'output.watch_names' names " + std::to_string(names.size()) +
                                                           " points; accepted: 1 to " + std::to_string(max_watched_points)));
    return;
  }
  for (std::size_t k = 0; k < names.size(); ++k) {
    const bool repeated = std::find(names.begin(), names.begin() + static_cast<std::ptrdiff_t>(k), names[k]) !=
                          names.begin() + static_cast<std::ptrdiff_t>(k);
    if (!is_file_name(names[k]) || names[k].find('.') != std::string::npos || repeated) {
      out.push_back(table.diagnose("output.watch_names", "key 'output.watch_names': '" + printable(names[k]) +
                                                             "'" + (repeated ? " is named twice" : "") +
                                                             "; accepted: distinct names of 1 to 64 letters, digits, '_' and '-'"));
      return;
    }
  }
  const bool defaults = xs == 0 && ys == 0 && table.text("output.watch_names") == default_watch_names;
  if (!defaults && (xs != names.size() || ys != names.size())) {
    out.push_back(table.diagnose("output.watch_x", "keys 'output.watch_x' and 'output.watch_y' hold " + std::to_string(xs) +
                                                       " and " + std::to_string(ys) + " coordinates for " +
                                                       std::to_string(names.size()) +
                                                       " watched points; accepted: one x and one y per name"));
  }
}

// [critical_state]: the parameters of the suffusion strains and of the critical-state skeleton,
// the parameter table's keys with the dam's set of thesis Table 7.1 as the default (Table 6.4
// but for e_hc_cr0, e_hf_cr0, xi and lambda).
void add_critical_state_keys(std::vector<BoundKey<FemScene>>& keys) {
  const CriticalStateParams dam = thesis_table_7_1_critical_state();
  for (const CriticalStateParameterEntry& p : critical_state_parameters) {
    KeySpec key = key_spec(p);
    key.fallback = dam.*p.member / p.to_si;
    keys.push_back({key, by_hand});  // into FemScene::critical_state through the table's members
  }
}

std::vector<BoundKey<FemScene>> make_fem_keys() {
  using K = ValueKind;
  using namespace units;
  constexpr double megapascal = 1e6;
  std::vector<BoundKey<FemScene>> keys{
      {{"kind", K::text, "-", 1.0, {}, true, {}, {"fem"}, "scene kind"}, by_hand},
      {{"name", K::name, "-", 1.0, {}, true, {}, {}, "scene name, written into run files"}, &FemScene::name},
      {{"description", K::text, "-", 1.0, std::string(), false, {}, {}, "free text"}, &FemScene::description},
      {{"threads", K::integer, "-", 1.0, std::int64_t{2}, false, closed(1, 256), {},
        "OpenMP threads of the assembly; results are bit-identical for a given count"}, &FemScene::threads},

      {{"dam.length", K::real, "m", 1.0, 34.0, false, left_open(0.0, 1e4), {},
        "model length from the symmetry plane (thesis §7.4: 34)"}, &FemScene::length_m},
      {{"dam.foundation_height", K::real, "m", 1.0, 4.5, false, left_open(0.0, 1e3), {}, "foundation (thesis: 4.5)"}, &FemScene::foundation_height_m},
      {{"dam.height", K::real, "m", 1.0, 6.0, false, left_open(0.0, 1e3), {}, "dam above the foundation (thesis: 6)"}, &FemScene::dam_height_m},
      {{"dam.crest_half_width", K::real, "m", 1.0, 4.0, false, left_open(0.0, 1e3), {},
        "half the crest (the thesis shows it only in Fig 7.2; 4 m is our reading)"}, &FemScene::crest_half_width_m},
      {{"dam.slope", K::real, "-", 1.0, 2.0, false, left_open(0.0, 20.0), {},
        "slope run per rise (Fig 7.2 read as 1:2)"}, &FemScene::slope_run_per_rise},
      {{"mesh.element_size", K::real, "m", 1.0, 1.0, false, closed(0.01, 10.0), {},
        "target element size of the built-in mesher (1 m: 266 elements; 0.05 m: 99,600)"}, &FemScene::element_size_m},

      {{"seepage.width", K::real, "m", 1.0, 1.0, false, left_open(0.0, 1e3), {},
        "the seepage point: bottom nodes with x at most this (thesis: nodes of high permeability "
        "at the foundation bottom next to the symmetry plane)"}, &FemScene::seepage_width_m},
      {{"seepage.head_drop", K::real, "m", 1.0, 4.0, false, left_open(0.0, 1e3), {},
        "a constant head at the seepage point below the ground surface's (the surface is drained, head 0); "
        "or give a history (seepage.history_times and history_heads, or seepage.history_file)"}, by_hand},
      {{"seepage.history_times", K::real_list, "d", day, std::vector<double>{}, false, closed(0.0, 1e5), {},
        "a head history: its days, increasing (the head is linear between them and held outside)"}, by_hand},
      {{"seepage.history_heads", K::real_list, "m", 1.0, std::vector<double>{}, false, closed(0.0, 1e3), {},
        "the head drop at the seepage point at each of seepage.history_times"}, by_hand},
      {{"seepage.history_file", K::text, "-", 1.0, std::string(), false, {}, {},
        "a head history as CSV, columns time_d and head_m (a header row, then one row per reading; its path "
        "relative to the scene file)"}, by_hand},

      {{"soil.young_modulus", K::real, "MPa", megapascal, 45.0, false, left_open(0.0, 1e5), {},
        "drained Young's modulus (Table 7.1's K_0 = 50 MPa, G_0 = 16.7 MPa give 45 MPa)"}, &FemScene::young_modulus_Pa},
      {{"soil.poisson_ratio", K::real, "-", 1.0, 0.35, false, open(-1.0, 0.5), {},
        "drained Poisson's ratio (from K_0, G_0 of Table 7.1: 0.35)"}, &FemScene::poisson_ratio},
      {{"soil.lateral_stress_ratio", K::real, "-", 1.0, 0.5, false, left_open(0.0, 3.0), {},
        "K_0 = sigma'_h / sigma'_v of the initial geostatic stress"}, &FemScene::lateral_stress_ratio},
      {{"soil.suffusion_strains", K::boolean, "-", 1.0, true, false, {}, {},
        "erosion deforms the skeleton: the strains at constant stress of the critical-state model "
        "(thesis Eqs 6.41-6.43, the [critical_state] parameters) at every Gauss point; false: none"}, &FemScene::suffusion_strains},
      {{"soil.skeleton", K::text, "-", 1.0, std::string("elastic"), false, {}, {"elastic", "critical_state"},
        "the skeleton's response to loading: elastic (young_modulus, poisson_ratio) or critical_state "
        "(thesis Eqs 6.31-6.39 with the [critical_state] parameters: the tangent at each Gauss point's state)"}, by_hand},
      {{"soil.solid_density", K::real, "kg/m^3", 1.0, 2650.0, false, closed(1000.0, 5000.0), {},
        "rho_s (Table 7.1: 2.65 g/cm^3)"}, &FemScene::solid_density_kg_m3},
      {{"soil.fluid_density", K::real, "kg/m^3", 1.0, 1000.0, false, closed(500.0, 2000.0), {},
        "rho_f (Table 7.1: 1.00 g/cm^3)"}, &FemScene::fluid_density_kg_m3},
      {{"soil.initial_porosity", K::real, "-", 1.0, 0.375, false, open(0.0, 1.0), {},
        "phi_0 (Table 7.1: e_0 = 0.6)"}, &FemScene::initial_porosity},
      {{"soil.initial_fines_content", K::real, "-", 1.0, 0.4, false, open(0.0, 1.0), {}, "f_c0 (Table 7.1: 0.4)"}, &FemScene::initial_fines_content},
      {{"soil.permeability_law", K::text, "-", 1.0, std::string("porosity"), false, {}, {"porosity", "fines_content"},
        "porosity: Eq 7.10 (Ch. 7); fines_content: Eq 6.16 (Ch. 6)"}, &FemScene::permeability_law},
      {{"soil.permeability", K::real, "m/s", metre_per_second, 7.5e-5, false, left_open(0.0, 1.0), {},
        "k_0: hydraulic conductivity of the initial state (Table 7.1)"}, &FemScene::permeability_m_s},
      {{"soil.porosity_exponent", K::real, "-", 1.0, 3.0, false, closed(0.0, 20.0), {}, "k_1 of Eq 7.10 (Table 7.1: 3)"}, &FemScene::porosity_exponent},
      {{"soil.solid_fraction_exponent", K::real, "-", 1.0, 2.0, false, closed(0.0, 20.0), {},
        "k_2 of Eq 7.10 (Table 7.1: 2)"}, &FemScene::solid_fraction_exponent},
      {{"soil.pore_geometry_index", K::real, "-", 1.0, 0.9, false, closed(0.0, 20.0), {}, "m_k of Eq 6.16"}, &FemScene::pore_geometry_index},

      {{"erosion.rate_coefficient", K::real, "1/s/(m/s)^a_e", 1.0, 2.5e3, false, closed(0.0, 1e20), {},
        "lambda_e of Eq 7.42 for v_f in m/s and time in s. Table 7.1's 1.1e-7 states no units; the "
        "default brings the slope crest and toe to f_rhs near day 300, as the thesis' Fig 7.5 shows. "
        "0: no erosion (the run that separates the consolidation from the erosion's share)"}, &FemScene::rate_coefficient},
      {{"erosion.velocity_exponent", K::real, "-", 1.0, 2.0, false, closed(1.0, 10.0), {},
        "a_e (Table 7.1: 2; at least 1, or the Jacobian is infinite at q = 0)"}, &FemScene::velocity_exponent},
      {{"erosion.stress_exponent", K::real, "-", 1.0, 0.5, false, closed(0.0, 10.0), {}, "b_e (Table 7.1: 0.5)"}, &FemScene::stress_exponent},
      {{"erosion.reference_stress", K::real, "kPa", kilopascal, 30.0, false, left_open(0.0, 1e5), {},
        "p_ref (Table 7.1: 30 kPa)"}, &FemScene::reference_stress_Pa},
      {{"erosion.residual_fines_content", K::real, "-", 1.0, 0.2, false, closed(0.0, 1.0), {},
        "f_rhs: no erosion below it (thesis §7.4: 0.2)"}, &FemScene::residual_fines_content},
      {{"erosion.fines_dispersion", K::real, "m^2/s", 1.0, 1e-6, false, closed(0.0, 1.0), {},
        "D_0: the flux-independent part of the dispersion of the suspended fines (not in the thesis)"}, &FemScene::fines_dispersion_m2_s},
      {{"erosion.dispersivity", K::real, "m", 1.0, 1.0, false, closed(0.0, 100.0), {},
        "alpha_L: dispersion D = D_0 + alpha_L |q| (about a tenth of the flow path, the field-scale "
        "rule; at least half the element size keeps the Galerkin fines concentration from undershooting)"}, &FemScene::dispersivity_m},

      {{"time.duration", K::real, "d", day, 350.0, false, left_open(0.0, 1e5), {}, "simulated time (thesis: 350 days)"}, &FemScene::duration_s},
      {{"time.initial_step", K::real, "s", second, 10.0, false, left_open(0.0, 1e9), {},
        "first drained step (the seepage transient after the undrained start)"}, &FemScene::initial_step_s},
      {{"time.min_step", K::real, "s", second, 1e-3, false, left_open(0.0, 1e9), {},
        "a step that fails below this ends the run"}, &FemScene::min_step_s},
      {{"time.max_step", K::real, "d", day, 2.0, false, left_open(0.0, 1e5), {}, "largest step"}, &FemScene::max_step_s},
      {{"time.max_steps", K::integer, "-", 1.0, std::int64_t{100000}, false, closed(1, 1e6), {},
        "the run stops, failed, after this many steps (one series row each): the bound on its run file"}, &FemScene::max_steps},
      {{"output.times", K::real_list, "d", day, std::vector<double>{150.0, 250.0, 300.0, 350.0}, false,
        closed(0.0, 1e5), {}, "days at which the fields are written (thesis Figs 7.3-7.6)"}, &FemScene::output_times_s},
      {{"output.watch_radius", K::real, "m", 1.0, 0.5, false, left_open(0.0, 100.0), {},
        "the series' f_c at a watched node (slope crest, toe, seepage point) is the mean over the soil within this "
        "distance of it (at least its nearest Gauss point): the value at a corner of the outline is its element's "
        "least accurate"}, &FemScene::watch_radius_m},
      {{"output.watch_names", K::text, "-", 1.0, std::string(default_watch_names), false, {}, {},
        "the watched points' names, separated by spaces (each 1 to 64 letters, digits, '_' and '-'): their series "
        "are settlement_<name>, horizontal_displacement_<name>, piezometer_head_<name>, fines_content_<name>, "
        "gradient_<name>, mean_stress_<name> and deviatoric_stress_<name>"}, by_hand},
      {{"output.watch_x", K::real_list, "m", 1.0, std::vector<double>{}, false, closed(0.0, 1e4), {},
        "the watched points' x (from the symmetry plane), one per name; empty: the crest, slope crest, slope toe "
        "and seepage point of the outline"}, by_hand},
      {{"output.watch_y", K::real_list, "m", 1.0, std::vector<double>{}, false, closed(0.0, 1e4), {},
        "the watched points' y (from the foundation bottom), one per name"}, by_hand},
      {{"output.checkpoint_steps", K::integer, "-", 1.0, std::int64_t{20}, false, closed(1, 1e9), {},
        "commit the run file (series and restart state) every this many steps"}, &FemScene::checkpoint_steps},
      {{"output.file", K::text, "-", 1.0, std::string(), false, {}, {}, "run file (default runs/<name>.h5)"}, by_hand},
  };
  add_critical_state_keys(keys);
  return keys;
}

const std::vector<BoundKey<FemScene>>& fem_keys() {
  static const std::vector<BoundKey<FemScene>> keys = make_fem_keys();
  return keys;
}

void check_fem(const SceneTable& table, std::vector<Diagnostic>& out) {
  const std::vector<double>& times = table.reals("output.times");
  for (std::size_t k = 0; k < times.size(); ++k) {
    if ((k > 0 && times[k] <= times[k - 1]) || times[k] > table.real("time.duration")) {
      out.push_back(table.diagnose("output.times", "key 'output.times' must increase and end at most at "
                                                   "time.duration (" +
                                                       format_number(table.real("time.duration") / units::day) + " d)"));
      break;
    }
  }
  constexpr std::size_t max_output_times = 100;  // each writes the whole mesh's fields
  if (times.size() > max_output_times) {
    out.push_back(table.diagnose("output.times", "key 'output.times' holds " + std::to_string(times.size()) +
                                                     " days; at most " + std::to_string(max_output_times) +
                                                     " are accepted (each writes the fields of the whole mesh)"));
  }
  if (table.real("time.min_step") > table.real("time.max_step") ||
      table.real("time.initial_step") > table.real("time.max_step")) {
    out.push_back(table.diagnose("time.min_step", "keys 'time.min_step' <= 'time.initial_step' <= 'time.max_step' required"));
  }
  if (table.real("seepage.width") >= table.real("dam.length")) {
    out.push_back(table.diagnose("seepage.width", "key 'seepage.width' must be below dam.length"));
  }
  check_head_history(table, out);
  check_watched_points(table, out);
}

}  // namespace

const SceneSchema& fem_schema() {
  static const SceneSchema schema{
      "fem",
      "The dam-on-foundation half model of thesis §7.4 solved by the five-field seepage-erosion "
      "FEM: seepage toward a seepage point at the foundation bottom erodes the fines.",
      key_specs(fem_keys()), check_fem};
  return schema;
}

}  // namespace config

FemScene make_fem_scene(const config::SceneTable& t) {
  FemScene s;
  config::fill_members(t, config::fem_keys(), s);
  s.critical_state_skeleton = t.text("soil.skeleton") == "critical_state";
  for (const CriticalStateParameterEntry& p : critical_state_parameters) s.critical_state.*p.member = t.real(p.key);
  s.head_drop_m = config::head_history(t);
  const std::vector<std::string> names = config::split_names(t.text("output.watch_names"));
  const std::vector<double>& xs = t.reals("output.watch_x");
  const std::vector<double>& ys = t.reals("output.watch_y");
  if (xs.empty()) {  // the outline's points (check_watched_points allows this for the default names only)
    const double top = s.foundation_height_m + s.dam_height_m;
    s.watched = {{"crest", 0.0, top}, {"slope_crest", s.crest_half_width_m, top},
                 {"slope_toe", s.toe_x_m(), s.foundation_height_m}, {"seepage_point", 0.5 * s.seepage_width_m, 0.0}};
  } else {
    for (std::size_t k = 0; k < names.size(); ++k) s.watched.push_back({names[k], xs[k], ys[k]});
  }
  s.scene_toml = t.text();
  s.run_file = t.text("output.file").empty() ? "runs/" + s.name + ".h5" : t.text("output.file");
  return s;
}

PermeabilityParams scene_permeability(const FemScene& s) {
  // Designated initialisers: a reordered member fails to compile instead of taking another's value.
  return {.law = s.permeability_law == "porosity" ? PermeabilityLaw::porosity : PermeabilityLaw::fines_content,
          .initial_m_s = s.permeability_m_s,
          .pore_geometry_index = s.pore_geometry_index,
          .porosity_exponent = s.porosity_exponent,
          .solid_fraction_exponent = s.solid_fraction_exponent};
}

ResidualFinesErosionParams scene_erosion_law(const FemScene& s) {
  return {.rate_coefficient = s.rate_coefficient,
          .velocity_exponent = s.velocity_exponent,
          .stress_exponent = s.stress_exponent,
          .reference_stress_Pa = s.reference_stress_Pa,
          .residual_fines_content = s.residual_fines_content};
}

}  // namespace suffusion
