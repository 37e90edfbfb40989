// The schema of dam parameter files: the keys of dam_params_fields.hpp, the lists' shapes, and
// the model's own check, whose problems are reported at the file key they come from.
#include <algorithm>
#include <cmath>
#include <cstring>
#include <type_traits>

#include "dam_params_fields.hpp"
#include "suffusion/common/config.hpp"
#include "suffusion/common/format.hpp"
#include "suffusion/element_files/dam_params_file.hpp"
#include "suffusion/element_files/parameter_keys.hpp"
#include "suffusion/predictor/parameter_tables.hpp"

namespace suffusion::config {

namespace {

using K = ValueKind;

// defaults: where given, each key may be left out and takes its member's value there.
template <class Owner, class Value, std::size_t N>
void add_fields(std::vector<KeySpec>& keys, const dam_fields::Field<Owner, Value> (&fields)[N], ValueKind kind,
                const std::string& c_prefix, const Owner* defaults = nullptr) {
  for (const auto& f : fields) {
    std::optional<config::Value> fallback;
    if constexpr (std::is_same_v<Value, double>) {
      if (defaults) fallback = defaults->*f.member;
    }
    keys.push_back({f.key, kind, f.unit, 1.0, fallback, defaults == nullptr, f.range, {},
                    std::string(f.doc) + " (C ABI: " + c_prefix + f.c_field + ")"});
  }
}

KeySpec text(const char* path, const char* doc) { return {path, K::text, "-", 1.0, std::string(), false, {}, {}, doc}; }

std::vector<KeySpec> keys() {
  std::vector<KeySpec> keys{
      {"kind", K::text, "-", 1.0, {}, true, {}, {"dam_params"}, "parameter file kind"},
      {"name", K::name, "-", 1.0, {}, true, {}, {}, "name of the set, written into run files and C headers"},
      text("description", "free text"),
  };
  add_fields(keys, dam_fields::soil, K::real, "suffusion_dam_params.");
  keys.push_back({"soil.permeability_law", K::text, "-", 1.0, {}, true, {}, {"porosity", "fines_content"},
                  "porosity: Eq 7.10 (fem_ref's); fines_content: Eq 6.16"});
  add_fields(keys, dam_fields::permeability, K::real, "suffusion_dam_params.");
  keys.push_back({"soil.suffusion_strains", K::boolean, "-", 1.0, {}, true, {}, {},
                  "erosion strains the cells (Eqs 6.41-6.43 with [critical_state]); false: the settlement "
                  "follows the head alone"});
  add_fields(keys, dam_fields::erosion, K::real, "suffusion_dam_params.");
  for (const CriticalStateParameterEntry& p : critical_state_parameters) {
    KeySpec key = key_spec(p);
    key.required = true;  // a fitted set states its soil in full
    key.fallback.reset();
    keys.push_back(key);
  }
  add_fields(keys, dam_fields::model, K::real, "suffusion_dam_params.");
  const DamSettings default_settings;  // how the model steps: each has a default
  add_fields(keys, dam_fields::settings, K::real, "suffusion_dam_settings.", &default_settings);
  add_fields(keys, dam_fields::cells, K::real_list, "suffusion_dam_params.cells[i].");
  keys.push_back({"points.names", K::text, "-", 1.0, {}, true, {}, {},
                  "the watched points' names, separated by spaces (0 to 8, each 1 to 64 letters, digits, '_' "
                  "and '-'): the run file's series are settlement_<name>, ..."});
  add_fields(keys, dam_fields::points, K::real_list, "suffusion_dam_params.points[j].");
  keys.push_back({"points.fines_cell", K::real_list, "-", 1.0, {}, true, {-1.0, dam_max_cells - 1.0, true, true}, {},
                  "the cell whose f_c each point reports (an integer; -1: none, the point keeps f_c0) (C ABI: "
                  "suffusion_dam_params.points[j].fines_cell)"});
  add_fields(keys, dam_fields::weights, K::real_list, "suffusion_dam_params.points[j].");
  keys.insert(keys.end(), {
      text("provenance.sweep", "the sweep whose runs were fitted"),
      text("provenance.training_runs", "the runs fitted, comma separated"),
      text("provenance.held_out_runs", "the runs held out and scored after the fit, comma separated"),
      text("provenance.git_describe", "the source that fitted it"),
      text("provenance.created_utc", "when the fit ran (ISO 8601, UTC)"),
      text("quality.names", "the fit's figures, separated by spaces (e.g. rms_settlement_crest_m)"),
      {"quality.values", K::real_list, "-", 1.0, std::vector<double>{}, false, {}, {},
       "the figures' values, one per name, in the units their names give"},
  });
  return keys;
}

Diagnostic count_problem(const SceneTable& t, const std::string& key, std::size_t given, std::size_t accepted,
                         const std::string& of) {
  return t.diagnose(key, "key '" + key + "' holds " + std::to_string(given) + " values; accepted: " +
                             std::to_string(accepted) + ", " + of);
}

// Names of series and figures: distinct, 1 to 64 letters, digits, '_' and '-'.
bool valid_names(const SceneTable& t, const std::string& key, const std::vector<std::string>& names,
                 std::vector<Diagnostic>& out) {
  for (auto name = names.begin(); name != names.end(); ++name) {
    const bool repeated = std::find(names.begin(), name, *name) != name;
    if (!is_file_name(*name) || name->find('.') != std::string::npos || repeated) {
      out.push_back(t.diagnose(key, "key '" + key + "': '" + printable(*name) + "'" + (repeated ? " is named twice" : "") +
                                        "; accepted: distinct names of 1 to 64 letters, digits, '_' and '-'"));
      return false;
    }
  }
  return true;
}

// The shapes of the lists: one entry per cell, per point, or per point and cell.
void check_shapes(const SceneTable& t, std::vector<Diagnostic>& out) {
  const std::size_t cells = t.reals("cells.area").size();
  if (cells < 1 || cells > dam_max_cells) {
    out.push_back(t.diagnose("cells.area", "key 'cells.area' holds " + std::to_string(cells) +
                                               " cells; accepted: 1 to " + std::to_string(dam_max_cells)));
    return;
  }
  for (const auto& f : dam_fields::cells) {
    const std::size_t given = t.reals(f.key).size();
    if (given != cells) out.push_back(count_problem(t, f.key, given, cells, "one per cell of cells.area"));
  }
  const std::vector<std::string> names = dam_fields::split_names(t.text("points.names"));
  if (names.size() > dam_max_points) {
    out.push_back(t.diagnose("points.names", "key 'points.names' names " + std::to_string(names.size()) +
                                                 " points; accepted: 0 to " + std::to_string(dam_max_points)));
    return;
  }
  if (!valid_names(t, "points.names", names, out)) return;
  const std::size_t points = names.size();
  for (const auto& f : dam_fields::points) {
    const std::size_t given = t.reals(f.key).size();
    if (given != points) out.push_back(count_problem(t, f.key, given, points, "one per point of points.names"));
  }
  const std::vector<double>& fines_cells = t.reals("points.fines_cell");
  if (fines_cells.size() != points) {
    out.push_back(count_problem(t, "points.fines_cell", fines_cells.size(), points, "one per point of points.names"));
  }
  for (const double cell : fines_cells) {
    if (cell != std::floor(cell) || cell >= static_cast<double>(cells)) {
      out.push_back(t.diagnose("points.fines_cell", "key 'points.fines_cell' holds " + format_number(cell) +
                                                        "; accepted: -1 (none) or a cell, 0 to " +
                                                        std::to_string(cells - 1)));
      break;
    }
  }
  for (const auto& f : dam_fields::weights) {
    const std::size_t given = t.reals(f.key).size();
    if (given != points * cells) {
      out.push_back(count_problem(t, f.key, given, points * cells,
                                  "points x cells, point-major (entry j * cells + i weighs cell i at point j)"));
    }
  }
  const std::vector<std::string> figures = dam_fields::split_names(t.text("quality.names"));
  if (valid_names(t, "quality.names", figures, out) && figures.size() != t.reals("quality.values").size()) {
    out.push_back(count_problem(t, "quality.values", t.reals("quality.values").size(), figures.size(),
                                "one per name of quality.names"));
  }
}

// The file key of a field the model's check names by its C field (dam_check.cpp): "cells[2].area_m2"
// -> "cells.area[2]", "erosion_scale" -> "model.erosion_scale".
std::string file_key(const ParameterProblem& problem) {
  const std::string parameter = problem.parameter;
  const auto match = [](const auto& fields, const std::string& c_field) -> const char* {
    for (const auto& f : fields) {
      if (c_field == f.c_field) return f.key;
    }
    return nullptr;
  };
  for (const char* array : {"cells[", "points["}) {
    if (parameter.rfind(array, 0) != 0) continue;
    const std::size_t close = parameter.find("].");
    const std::string index = parameter.substr(std::strlen(array), close - std::strlen(array));
    const std::string field = parameter.substr(close + 2);
    const char* key = array[0] == 'c' ? match(dam_fields::cells, field) : match(dam_fields::points, field);
    if (field == "fines_cell") key = "points.fines_cell";
    if (key != nullptr) return std::string(key) + "[" + index + "]";
  }
  for (const char* key : {match(dam_fields::soil, parameter), match(dam_fields::permeability, parameter),
                          match(dam_fields::erosion, parameter), match(dam_fields::model, parameter)}) {
    if (key != nullptr) return key;
  }
  if (parameter.rfind("settings.", 0) == 0) {
    if (const char* key = match(dam_fields::settings, parameter.substr(std::strlen("settings.")))) return key;
  }
  return problem.key != nullptr ? problem.key : parameter;  // critical_state.*: the table's key
}

void report(const SceneTable& t, ParameterProblem problem, std::vector<Diagnostic>& out) {
  const std::string key = file_key(problem);
  problem.key = key.c_str();
  const std::string listed = key.substr(0, key.find('['));
  out.push_back(t.diagnose(t.schema().find(listed) != nullptr ? listed : "kind", file_message(problem)));
}

void check_dam_params(const SceneTable& t, std::vector<Diagnostic>& out) {
  const std::size_t before = out.size();
  check_shapes(t, out);
  if (out.size() != before) return;
  const DamParamsFile file = make_dam_params(t);
  if (const ParameterCheck problem = check(file.model)) return report(t, *problem, out);
  if (const ParameterCheck problem = check(file.settings)) report(t, *problem, out);
}

}  // namespace

const SceneSchema& dam_params_schema() {
  static const SceneSchema schema{
      "dam_params",
      "Parameters of the dam reduced-order model (suffusion/dam.h): the soil (fem_ref's five-field model), "
      "the cells of the flow path and the watched points with their trained factors, the calibrated head "
      "range; written by `suffusion train fit-dam`. Values in SI, lists of one value per cell or point; the "
      "per-point weights of the cells are flat lists, point-major.",
      keys(), check_dam_params};
  return schema;
}

}  // namespace suffusion::config
