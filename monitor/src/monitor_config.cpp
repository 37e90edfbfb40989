#include "suffusion/monitor/monitor_config.hpp"

#include <cmath>
#include <map>
#include <sstream>

#include "suffusion/common/bad_input.hpp"
#include "suffusion/common/format.hpp"
#include "suffusion/common/scene_binding.hpp"
#include "suffusion/predictor/conventions.hpp"

namespace suffusion::monitor {

namespace {

using suffusion::config::BoundKey;
using suffusion::config::by_hand;
using suffusion::config::closed;
using suffusion::config::Diagnostic;
using suffusion::config::left_open;
using suffusion::config::SceneTable;
using K = suffusion::config::ValueKind;

std::vector<std::string> words(const std::string& text) {
  std::istringstream in(text);
  std::vector<std::string> out;
  for (std::string w; in >> w;) out.push_back(w);
  return out;
}

struct Unit {
  double to_si;
  const char* of;  // what it measures: "length", "fraction", "discharge", "time"
};

const std::map<std::string, Unit>& units_known() {
  static const std::map<std::string, Unit> known = {
      {"m", {1.0, "length"}},          {"cm", {1e-2, "length"}},       {"mm", {1e-3, "length"}},
      {"-", {1.0, "fraction"}},        {"%", {1e-2, "fraction"}},      {"m^2/s", {1.0, "discharge"}},
      {"l/s/m", {1e-3, "discharge"}},  {"s", {1.0, "time"}},          {"min", {60.0, "time"}},
      {"h", {3600.0, "time"}},         {"d", {units::day, "time"}},
  };
  return known;
}

struct QuantityInfo {
  DamObserved quantity;
  const char* measures;
  double min_si, max_si;  // the physical range a reading must fall in
};

// The quantities a sensor may read, with the ranges no dam's reading leaves.
const std::map<std::string, QuantityInfo>& quantities_known() {
  static const std::map<std::string, QuantityInfo> known = {
      {"settlement", {DamObserved::settlement, "length", -1.0, 1.0}},
      {"horizontal_displacement", {DamObserved::horizontal_displacement, "length", -1.0, 1.0}},
      {"piezometer_head", {DamObserved::piezometer_head, "length", -10.0, 1000.0}},
      {"fines_content", {DamObserved::fines_content, "fraction", 0.0, 1.0}},
      {"discharge", {DamObserved::discharge, "discharge", 0.0, 1.0}},
  };
  return known;
}

const std::map<std::string, DamTuned>& tuned_known() {
  static const std::map<std::string, DamTuned> known = {{"erosion_scale", DamTuned::erosion_scale},
                                                        {"permeability", DamTuned::permeability},
                                                        {"strain_weights", DamTuned::strain_weights},
                                                        {"head_weights", DamTuned::head_weights}};
  return known;
}

std::string choices(const auto& known) {
  std::string text;
  for (const auto& [name, value] : known) text += (text.empty() ? "" : ", ") + name;
  return text;
}

std::vector<BoundKey<MonitorConfig>> make_keys() {
  using units::day;
  const double inf = INFINITY;
  return {
      {{"kind", K::text, "-", 1.0, {}, true, {}, {"monitor"}, "file kind"}, by_hand},
      {{"name", K::name, "-", 1.0, {}, true, {}, {}, "monitor name, written into its log"}, &MonitorConfig::name},
      {{"description", K::text, "-", 1.0, std::string(), false, {}, {}, "free text"}, &MonitorConfig::description},
      {{"point.params", K::text, "-", 1.0, {}, true, {}, {},
        "the monitored dam's parameter file (kind = \"dam_params\"), relative to this file"}, by_hand},
      {{"input.file", K::text, "-", 1.0, std::string("-"), false, {}, {},
        "where the readings come from: a file relative to this one, or - for standard input"}, by_hand},
      {{"input.format", K::text, "-", 1.0, std::string("csv"), false, {}, {"csv", "json_lines"},
        "csv: a header naming the columns, then a row per reading; json_lines: a flat object per line"}, by_hand},
      {{"input.follow", K::boolean, "-", 1.0, false, false, {}, {},
        "keep reading the file as it grows (as tail -f); stop on SIGINT, SIGTERM or input.idle_stop"},
       &MonitorConfig::follow},
      {{"input.idle_stop", K::real, "s", 1.0, 0.0, false, closed(0.0, 1e9), {},
        "following: stop after this long without a new line (0: never)"}, &MonitorConfig::idle_stop_s},
      {{"input.time_field", K::text, "-", 1.0, std::string("time_d"), false, {}, {}, "the readings' time column"},
       &MonitorConfig::time_field},
      {{"input.time_unit", K::text, "-", 1.0, std::string("d"), false, {}, {"s", "min", "h", "d"},
        "the unit of the time column"}, by_hand},
      {{"input.head_field", K::text, "-", 1.0, std::string("head_m"), false, {}, {},
        "the column of the head drop at the seepage point, which drives the model"}, &MonitorConfig::head_field},
      {{"input.head_unit", K::text, "-", 1.0, std::string("m"), false, {}, {"m", "cm", "mm"}, "its unit"}, by_hand},
      {{"sensors.fields", K::text, "-", 1.0, std::string(), false, {}, {},
        "the sensors' columns, separated by spaces; the lists below hold one entry per sensor"}, by_hand},
      {{"sensors.quantities", K::text, "-", 1.0, std::string(), false, {}, {},
        "what each reads: " + choices(quantities_known())}, by_hand},
      {{"sensors.points", K::text, "-", 1.0, std::string(), false, {}, {},
        "the dam_params point each reads (any name for a discharge)"}, by_hand},
      {{"sensors.units", K::text, "-", 1.0, std::string(), false, {}, {},
        "each one's unit: m, cm, mm (lengths), - or % (fines content), m^2/s or l/s/m (discharge)"}, by_hand},
      {{"sensors.noise", K::real_list, "-", 1.0, std::vector<double>{}, false, left_open(0.0, inf), {},
        "each one's error, a standard deviation in its unit"}, by_hand},
      {{"filter.members", K::integer, "-", 1.0, std::int64_t{64}, false, closed(2.0, 64.0), {},
        "ensemble members (each a dam model)"}, by_hand},
      {{"filter.tuned", K::text, "-", 1.0, std::string("erosion_scale strain_weights"), false, {}, {},
        "the fitted factors the filter corrects by multipliers, separated by spaces: " + choices(tuned_known())},
       by_hand},
      {{"filter.prior_spread", K::real, "-", 1.0, 0.5, false, closed(0.0, 5.0), {},
        "sd of each multiplier's logarithm at the start"}, by_hand},
      {{"filter.inflation", K::real, "-", 1.0, 1.0, false, closed(1.0, 2.0), {},
        "the multipliers' spread after an analysis times this"}, by_hand},
      {{"filter.adaptive_inflation", K::real, "-", 1.0, 1.0, false, closed(1.0, 10.0), {},
        "the most the spread is inflated before an analysis to match the reading's innovation (1: never)"}, by_hand},
      {{"filter.correct_fines", K::boolean, "-", 1.0, true, false, {}, {}, "correct the cells' fines content too"},
       by_hand},
      {{"filter.seed", K::integer, "-", 1.0, std::int64_t{1}, false, closed(0.0, 9.0e15), {},
        "of the prior draw and the perturbations"}, by_hand},
      {{"alarms.quantities", K::text, "-", 1.0, std::string(), false, {}, {},
        "a limit per entry, separated by spaces: settlement (rises to it) or fines_content (falls to it)"}, by_hand},
      {{"alarms.points", K::text, "-", 1.0, std::string(), false, {}, {}, "each limit's point"}, by_hand},
      {{"alarms.limits", K::real_list, "-", 1.0, std::vector<double>{}, false, {}, {},
        "each limit, SI (m for a settlement, - for a fines content)"}, by_hand},
      {{"alarms.warning_leads", K::real_list, "d", day, std::vector<double>{}, false, closed(0.0, 1e5), {},
        "a warning when the limit may be reached (5 % quantile) within this"}, by_hand},
      {{"alarms.alarm_leads", K::real_list, "d", day, std::vector<double>{}, false, closed(0.0, 1e5), {},
        "an alarm when within this (at most the warning lead)"}, by_hand},
      {{"alarms.horizon", K::real, "d", day, 365.0, false, left_open(0.0, 1e5), {},
        "how far the forecasts behind the times to a limit look, the head held at its last reading"},
       &MonitorConfig::horizon_s},
      {{"alarms.consecutive", K::integer, "-", 1.0, std::int64_t{3}, false, closed(1.0, 1000.0), {},
        "readings in a row with a cause before its alarm is raised (and without before it clears)"}, by_hand},
      {{"alarms.innovation_probability", K::real, "-", 1.0, 0.99, false, {0.0, 1.0, false, false}, {},
        "the central chi-square band of the normalised innovation squared"},
       &MonitorConfig::innovation_probability},
      {{"screen.gap", K::real, "d", day, 0.0, false, closed(0.0, 1e5), {},
        "a longer time between readings is reported (0: never)"}, &MonitorConfig::gap_s},
      {{"screen.stuck_count", K::integer, "-", 1.0, std::int64_t{5}, false, closed(2.0, 1e6), {},
        "equal readings of a sensor in a row that make it stuck (left out until it changes)"}, by_hand},
      {{"output.log", K::text, "-", 1.0, std::string(), false, {}, {},
        "the HDF5 log (default runs/monitor/<name>.h5)"}, by_hand},
      {{"output.commit_every", K::integer, "-", 1.0, std::int64_t{1}, false, closed(1.0, 1e6), {},
        "readings between the log's commits (each rewrites the log; a killed monitor resumes at the last)"},
       by_hand},
  };
}

const std::vector<BoundKey<MonitorConfig>>& keys() {
  static const std::vector<BoundKey<MonitorConfig>> k = make_keys();
  return k;
}

// Every list of [sensors] or [alarms] holds one entry per field; each name known.
void check_lists(const SceneTable& t, std::vector<Diagnostic>& out) {
  const std::size_t sensors = words(t.text("sensors.fields")).size();
  for (const char* key : {"sensors.quantities", "sensors.points", "sensors.units"}) {
    if (words(t.text(key)).size() != sensors) {
      out.push_back(t.diagnose(key, std::string("key '") + key + "' holds " + std::to_string(words(t.text(key)).size()) +
                                        " names; accepted: " + std::to_string(sensors) + ", one per sensors.fields"));
    }
  }
  if (t.reals("sensors.noise").size() != sensors) {
    out.push_back(t.diagnose("sensors.noise", "key 'sensors.noise' holds " + std::to_string(t.reals("sensors.noise").size()) +
                                                  " values; accepted: " + std::to_string(sensors) + ", one per sensor"));
  }
  const std::vector<std::string> quantities = words(t.text("sensors.quantities")), units = words(t.text("sensors.units"));
  for (std::size_t k = 0; k < quantities.size() && k < units.size(); ++k) {
    const auto q = quantities_known().find(quantities[k]);
    if (q == quantities_known().end()) {
      out.push_back(t.diagnose("sensors.quantities", "sensor " + std::to_string(k + 1) + "'s quantity '" + quantities[k] +
                                                         "' is unknown; accepted: " + choices(quantities_known())));
      continue;
    }
    const auto u = units_known().find(units[k]);
    if (u == units_known().end() || std::string(u->second.of) != q->second.measures) {
      out.push_back(t.diagnose("sensors.units", "sensor " + std::to_string(k + 1) + "'s unit '" + units[k] + "' is not one of a " +
                                                    q->second.measures + " (" + quantities[k] + ")"));
    }
  }
  for (const std::string& name : words(t.text("filter.tuned"))) {
    if (!tuned_known().count(name)) {
      out.push_back(t.diagnose("filter.tuned", "key 'filter.tuned' names '" + name + "'; accepted: " + choices(tuned_known())));
    }
  }
  const std::vector<std::string> limit_quantities = words(t.text("alarms.quantities"));
  for (const std::string& name : limit_quantities) {
    if (name != "settlement" && name != "fines_content") {
      out.push_back(t.diagnose("alarms.quantities", "key 'alarms.quantities' names '" + name +
                                                        "'; accepted: settlement, fines_content"));
    }
  }
  const std::size_t limits = limit_quantities.size();
  for (const char* key : {"alarms.limits", "alarms.warning_leads", "alarms.alarm_leads"}) {
    if (t.reals(key).size() != limits) {
      out.push_back(t.diagnose(key, std::string("key '") + key + "' holds " + std::to_string(t.reals(key).size()) +
                                        " values; accepted: " + std::to_string(limits) + ", one per alarms.quantities"));
    }
  }
  if (words(t.text("alarms.points")).size() != limits) {
    out.push_back(t.diagnose("alarms.points", "key 'alarms.points' holds " + std::to_string(words(t.text("alarms.points")).size()) +
                                                  " names; accepted: " + std::to_string(limits) + ", one per limit"));
  }
  const std::vector<double>& warning = t.reals("alarms.warning_leads"), &alarm = t.reals("alarms.alarm_leads");
  for (std::size_t k = 0; k < warning.size() && k < alarm.size(); ++k) {
    if (alarm[k] > warning[k]) {
      out.push_back(t.diagnose("alarms.alarm_leads", "limit " + std::to_string(k + 1) + "'s alarm lead is longer than its "
                                                      "warning lead; accepted: alarm_leads[k] <= warning_leads[k]"));
    }
  }
}

std::string limit_name(DamModel::Quantity q, const std::string& point, double limit) {
  return q == DamModel::Quantity::settlement ? point + " settlement " + format_number(limit * 1e3) + " mm"
                                             : point + " fines content " + format_number(limit);
}

}  // namespace

namespace config {
const suffusion::config::SceneSchema& monitor_schema() {
  static const suffusion::config::SceneSchema schema{
      "monitor",
      "suffusion monitor: a monitored dam (its dam_params file), its readings (which column is which sensor, "
      "unit and noise), the ensemble filter, the alarms and the log.",
      suffusion::config::key_specs(keys()), check_lists};
  return schema;
}
}  // namespace config

MonitorConfig make_monitor_config(const SceneTable& t) {
  MonitorConfig c;
  suffusion::config::fill_members(t, keys(), c);
  c.params_file = t.beside_file(t.text("point.params"));
  c.input_file = t.text("input.file") == "-" ? "-" : t.beside_file(t.text("input.file"));
  c.format = t.text("input.format") == "json_lines" ? InputFormat::json_lines : InputFormat::csv;
  c.time_to_s = units_known().at(t.text("input.time_unit")).to_si;
  c.head_to_m = units_known().at(t.text("input.head_unit")).to_si;
  const std::vector<std::string> fields = words(t.text("sensors.fields")), quantities = words(t.text("sensors.quantities")),
                                 points = words(t.text("sensors.points")), units = words(t.text("sensors.units"));
  const std::vector<double>& noise = t.reals("sensors.noise");
  for (std::size_t k = 0; k < fields.size(); ++k) {
    const QuantityInfo& q = quantities_known().at(quantities[k]);
    const double to_si = units_known().at(units[k]).to_si;
    c.sensors.push_back({fields[k], q.quantity, points[k], units[k], to_si, noise[k] * to_si, q.min_si, q.max_si});
  }
  c.filter.members = static_cast<int>(t.integer("filter.members"));
  c.filter.tuned = 0;
  for (const std::string& name : words(t.text("filter.tuned"))) c.filter.tuned |= 1u << static_cast<int>(tuned_known().at(name));
  c.filter.prior_spread.fill(t.real("filter.prior_spread"));
  c.filter.inflation = t.real("filter.inflation");
  c.filter.adaptive_inflation = t.real("filter.adaptive_inflation");
  c.filter.correct_fines = t.boolean("filter.correct_fines");
  c.filter.seed = static_cast<std::uint64_t>(t.integer("filter.seed"));
  const std::vector<std::string> limit_quantities = words(t.text("alarms.quantities")), limit_points = words(t.text("alarms.points"));
  for (std::size_t k = 0; k < limit_quantities.size(); ++k) {
    const DamModel::Quantity q =
        limit_quantities[k] == "settlement" ? DamModel::Quantity::settlement : DamModel::Quantity::fines_content;
    const double limit = t.reals("alarms.limits")[k];
    c.limits.push_back({q, limit_points[k], limit, t.reals("alarms.warning_leads")[k], t.reals("alarms.alarm_leads")[k],
                        limit_name(q, limit_points[k], limit)});
  }
  c.consecutive = static_cast<int>(t.integer("alarms.consecutive"));
  c.stuck_count = static_cast<int>(t.integer("screen.stuck_count"));
  c.log_file = t.text("output.log").empty() ? "runs/monitor/" + c.name + ".h5" : t.text("output.log");
  c.commit_every = static_cast<int>(t.integer("output.commit_every"));
  c.config_toml = t.text();
  return c;
}

ReadingLayout reading_layout(const MonitorConfig& c) {
  ReadingLayout layout{c.format, c.time_field, c.time_to_s, {}};
  layout.sensors.push_back({c.head_field, c.head_to_m, 0.0, 1000.0});
  for (const SensorConfig& s : c.sensors) layout.sensors.push_back({s.field, s.to_si, s.min_si, s.max_si});
  return layout;
}

}  // namespace suffusion::monitor
