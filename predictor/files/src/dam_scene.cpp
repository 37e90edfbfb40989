#include "suffusion/element_files/dam_scene.hpp"

#include <cmath>

#include "suffusion/common/bad_input.hpp"
#include "suffusion/common/output_bounds.hpp"
#include "suffusion/common/scene_binding.hpp"
#include "suffusion/element_files/head_history.hpp"
#include "suffusion/predictor/conventions.hpp"

namespace suffusion {

namespace config {
namespace {

// Output times closer than this share of the interval to the duration are the duration: 350 d
// in steps of 0.1 d does not end in a step of 1e-9 s.
constexpr double same_time_share = 1e-9;

std::vector<BoundKey<DamScene>> make_dam_keys() {
  using K = ValueKind;
  using units::day;
  return {
      {{"kind", K::text, "-", 1.0, {}, true, {}, {"dam"}, "scene kind"}, by_hand},
      {{"name", K::name, "-", 1.0, {}, true, {}, {}, "scene name, written into run files"}, &DamScene::name},
      {{"description", K::text, "-", 1.0, std::string(), false, {}, {}, "free text"}, &DamScene::description},
      {{"params", K::text, "-", 1.0, {}, true, {}, {},
        "the dam model's parameter file (kind = \"dam_params\", written by `suffusion train fit-dam`), relative "
        "to the scene file; `predict --params` overrides it"}, by_hand},
      {{"head.times", K::real_list, "d", day, std::vector<double>{}, false, closed(0.0, 1e5), {},
        "a head history: its days, increasing (the head is linear between them and held outside)"}, by_hand},
      {{"head.heads", K::real_list, "m", 1.0, std::vector<double>{}, false, closed(0.0, 1e3), {},
        "the head drop at the seepage point at each of head.times"}, by_hand},
      {{"head.file", K::text, "-", 1.0, std::string(), false, {}, {},
        "a head history as CSV, columns time_d and head_m (a header row, then one row per reading; its path "
        "relative to the scene file); give it or head.times and head.heads"}, by_hand},
      {{"time.duration", K::real, "d", day, {}, false, left_open(0.0, 1e5), {},
        "predicted time (default: the last head reading's)"}, by_hand},
      {{"time.output_interval", K::real, "d", day, 1.0, false, left_open(0.0, 1e5), {},
        "time between run-file rows (the model also steps at every head reading)"}, &DamScene::output_interval_s},
      {{"output.file", K::text, "-", 1.0, std::string(), false, {}, {}, "run file (default runs/<name>.h5)"}, by_hand},
  };
}

const std::vector<BoundKey<DamScene>>& dam_keys() {
  static const std::vector<BoundKey<DamScene>> keys = make_dam_keys();
  return keys;
}

// The history of [head]; BadInput naming the key, or the file, line and value.
PiecewiseLinear head_history(const SceneTable& table) {
  return table_head_history(table, "head.file", "head.times", "head.heads");
}

double duration_s(const SceneTable& table, const PiecewiseLinear& head) {
  return table.given("time.duration") ? table.real("time.duration") : head.x.back();
}

void check_dam(const SceneTable& table, std::vector<Diagnostic>& out) {
  const bool file = !table.text("head.file").empty();
  const bool lists = table.given("head.times") || table.given("head.heads");
  if (file == lists) {
    out.push_back(table.diagnose(file ? "head.file" : "kind",
                                 file ? "keys 'head.file' and 'head.times' both give a head history; accepted: one of them"
                                      : "no head history; accepted: head.file, or head.times with head.heads"));
    return;
  }
  PiecewiseLinear head;
  try {
    head = head_history(table);
  } catch (const BadInput& e) {
    out.push_back(table.diagnose(file ? "head.file" : "head.times", e.what()));
    return;
  }
  if (head.x.empty()) {
    out.push_back(table.diagnose("head.times", "key 'head.times' is empty; accepted: at least one reading"));
    return;
  }
  const double duration = duration_s(table, head);
  if (!(duration > 0.0)) {
    out.push_back(table.diagnose("time.duration", "the last head reading is at day 0, so time.duration is needed; "
                                                  "accepted: time.duration > 0 d"));
    return;
  }
  const double interval = table.real("time.output_interval");
  if (interval > duration) {
    out.push_back(table.diagnose("time.output_interval",
                                 "key 'time.output_interval' = " + format_number(interval / units::day) +
                                     " d is longer than the duration, " + format_number(duration / units::day) +
                                     " d; accepted: time.output_interval <= the duration"));
  }
  check_series_rows(table, "time.output_interval", std::ceil(duration / interval) + 1.0,
                    "the duration / time.output_interval + 1", out);
}

}  // namespace

const SceneSchema& dam_schema() {
  static const SceneSchema schema{
      "dam",
      "The dam reduced-order model (suffusion/dam.h) of a dam_params file under a head history at the seepage "
      "point: settlement, displacement, piezometer heads and fines content of the watched points.",
      key_specs(dam_keys()), check_dam};
  return schema;
}

}  // namespace config

DamScene make_dam_scene(const config::SceneTable& table) {
  DamScene scene;
  config::fill_members(table, config::dam_keys(), scene);
  scene.params_file = table.beside_file(table.text("params"));
  scene.head_m = config::head_history(table);
  scene.duration_s = config::duration_s(table, scene.head_m);
  scene.run_file = table.text("output.file").empty() ? "runs/" + scene.name + ".h5" : table.text("output.file");
  scene.scene_toml = table.text();
  return scene;
}

std::vector<double> dam_output_times_s(const DamScene& scene) {
  std::vector<double> times;
  const double last = scene.duration_s - config::same_time_share * scene.output_interval_s;
  for (double k = 0.0; k * scene.output_interval_s < last; k += 1.0) times.push_back(k * scene.output_interval_s);
  times.push_back(scene.duration_s);
  return times;
}

}  // namespace suffusion
