#include "dam_predict.hpp"

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <ostream>

#include "suffusion/common/bad_input.hpp"
#include "suffusion/common/format.hpp"
#include "suffusion/common/run_file.hpp"
#include "suffusion/element_files/dam_params_file.hpp"
#include "suffusion/predictor/conventions.hpp"
#include "suffusion/predictor/dam_model.hpp"
#include "suffusion/training/chart.hpp"

namespace suffusion::cli {

namespace {

struct DamPrediction {
  std::vector<DamOutput> rows;  // at dam_output_times_s
  std::size_t steps = 0;        // readings stepped to
  double stepping_wall_s = 0.0;
};

// The readings the model steps to: every output time and every head reading within the
// duration (the corners of the history), after time 0.
std::vector<DamReading> readings(const DamScene& scene, const std::vector<double>& output_times_s) {
  std::vector<double> times = output_times_s;
  for (const double t : scene.head_m.x) {
    if (t < scene.duration_s) times.push_back(t);
  }
  std::sort(times.begin(), times.end());
  times.erase(std::unique(times.begin(), times.end()), times.end());
  std::vector<DamReading> path;
  for (const double t : times) {
    if (t > 0.0) path.push_back({t, scene.head_m.at(t)});
  }
  return path;
}

DamPrediction run(const DamScene& scene, const DamParamsFile& set) {
  // The set passed its file's check, and the head at day 0 is a checked reading (0 to 1000 m,
  // head_history.hpp): the model's preconditions hold.
  DamModelParams params = set.model;
  params.initial_head_m = scene.head_m.at(0.0);
  DamModel model(params, set.settings);
  const std::vector<double> output_times = dam_output_times_s(scene);
  DamPrediction p;
  p.rows.push_back(model.output());
  const auto start = std::chrono::steady_clock::now();
  for (const DamReading& reading : readings(scene, output_times)) {
    DamOutput out{};
    if (const suffusion_status s = model.step(reading, out); s != SUFFUSION_OK) {
      throw BadInput("scene " + scene.name + ": the dam model cannot step to day " +
                     format_number(reading.time_s / units::day) + ": " + suffusion_status_message(s));
    }
    ++p.steps;
    if (std::binary_search(output_times.begin(), output_times.end(), reading.time_s)) p.rows.push_back(out);
  }
  p.stepping_wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return p;
}

struct Column {
  SeriesSpec spec;
  double (*value)(const DamOutput& out, int index);
  int index;  // the point or cell
};

std::vector<Column> columns(const DamParamsFile& set) {
  std::vector<Column> c{{{"head_drop", "m", "h at the seepage point (the scene's history, linear between readings)"},
                         [](const DamOutput& o, int) { return o.head_m; }, 0}};
  for (int j = 0; j < set.model.point_count; ++j) {
    const std::string& name = set.point_names[static_cast<std::size_t>(j)];
    c.push_back({{"settlement_" + name, "m", "downward displacement at " + name + " since the undrained start"},
                 [](const DamOutput& o, int k) { return o.settlement_m[k]; }, j});
    c.push_back({{"horizontal_displacement_" + name, "m", "displacement away from the symmetry plane at " + name},
                 [](const DamOutput& o, int k) { return o.horizontal_displacement_m[k]; }, j});
    c.push_back({{"piezometer_head_" + name, "m", "excess pore-pressure head at " + name},
                 [](const DamOutput& o, int k) { return o.piezometer_head_m[k]; }, j});
    c.push_back({{"fines_content_" + name, "-", "f_c at " + name + " (its cell's)"},
                 [](const DamOutput& o, int k) { return o.fines_content[k]; }, j});
  }
  for (int i = 0; i < set.model.cell_count; ++i) {
    c.push_back({{"fines_content_cell" + std::to_string(i), "-", "f_c of cell " + std::to_string(i) + " of the flow path"},
                 [](const DamOutput& o, int k) { return o.cell_fines_content[k]; }, i});
  }
  c.push_back({{"eroded_fraction", "-", "fines detached over the section's initial fines"},
               [](const DamOutput& o, int) { return o.eroded_fraction; }, 0});
  c.push_back({{"discharge", "m^2/s", "seepage discharge per metre of dam"},
               [](const DamOutput& o, int) { return o.discharge_m2_s; }, 0});
  c.push_back({{"flags", "-", "SUFFUSION_FLAG_*: 1 a cell has failed, 2 the head is outside the calibrated range"},
               [](const DamOutput& o, int) { return static_cast<double>(o.flags); }, 0});
  return c;
}

void write_run(const std::string& file, const DamScene& scene, const DamParamsFile& set, const DamPrediction& p) {
  const std::vector<Column> cols = columns(set);
  std::vector<SeriesSpec> specs;
  for (const Column& c : cols) specs.push_back(c.spec);
  RunWriterOptions options;
  options.overwrite = true;
  RunWriter writer(file,
                   {"predictor", std::string(SUFFUSION_VERSION) + " dam model, parameters: " + set.name, scene.name,
                    scene.scene_toml, 0, 1},
                   specs, options);
  std::vector<double> row(cols.size());
  unsigned flags = 0;
  for (const DamOutput& out : p.rows) {
    for (std::size_t c = 0; c < cols.size(); ++c) row[c] = cols[c].value(out, cols[c].index);
    writer.append(out.time_s, row);
    flags |= out.flags;
  }
  for (std::size_t c = 1; c < cols.size(); ++c) {
    writer.write_summary("final_" + cols[c].spec.name, row[c], cols[c].spec.units,
                         "at the end: " + cols[c].spec.description);
  }
  writer.write_summary("flags_any", flags, "-", "SUFFUSION_FLAG_* of any row (bitwise or)");
  writer.write_summary("steps", static_cast<double>(p.steps), "-", "readings the model stepped to");
  writer.write_summary("wall_seconds_per_step", p.steps > 0 ? p.stepping_wall_s / static_cast<double>(p.steps) : 0.0,
                       "s", "wall time of a step of the model to the next reading");
  writer.close();
}

// The watched points' settlement [mm] and the cells' fines content against days, beside the
// run file.
void draw_charts(const std::string& run_file, const DamScene& scene, const DamParamsFile& set, const DamPrediction& p,
                 std::ostream& out) {
  std::vector<double> days;
  for (const DamOutput& o : p.rows) days.push_back(o.time_s / units::day);
  std::filesystem::path base = run_file;
  base.replace_extension();
  training::Chart fines{scene.name + ": fines content along the flow path", "time [d]", "f_c [-]", false, false, {},
                        "top right"};
  for (int i = 0; i < set.model.cell_count; ++i) {
    std::vector<double> f_c;
    for (const DamOutput& o : p.rows) f_c.push_back(o.cell_fines_content[i]);
    fines.series.push_back({"cell " + std::to_string(i), days, f_c});
  }
  training::draw_png(fines, base.string() + "-fines.png");
  out << "charts       " << base.string() << "-fines.png";
  if (set.model.point_count > 0) {
    training::Chart settlement{scene.name + ": predicted settlement", "time [d]", "settlement [mm]", false, false, {},
                               "top left"};
    for (int j = 0; j < set.model.point_count; ++j) {
      std::vector<double> mm;
      for (const DamOutput& o : p.rows) mm.push_back(1e3 * o.settlement_m[j]);
      settlement.series.push_back({set.point_names[static_cast<std::size_t>(j)], days, mm});
    }
    training::draw_png(settlement, base.string() + "-settlement.png");
    out << ", " << base.string() << "-settlement.png";
  }
  out << '\n';
}

void print_prediction(const DamParamsFile& set, const DamPrediction& p, std::ostream& out) {
  const DamOutput& last = p.rows.back();
  out << "prediction   day " << format_number(last.time_s / units::day) << ": eroded fraction "
      << format_fixed(100.0 * last.eroded_fraction, 2) << " %";
  for (int j = 0; j < set.model.point_count; ++j) {
    out << ", settlement " << set.point_names[static_cast<std::size_t>(j)] << " "
        << format_fixed(1e3 * last.settlement_m[j], 2) << " mm";
  }
  out << '\n';
  const auto flagged = std::count_if(p.rows.begin(), p.rows.end(),
                                     [](const DamOutput& o) { return (o.flags & SUFFUSION_FLAG_OUTSIDE_CALIBRATION) != 0; });
  if (flagged > 0) {
    out << "warning      the head is outside the calibrated range (" << format_number(set.settings.calibrated_head_min_m)
        << " to " << format_number(set.settings.calibrated_head_max_m) << " m) in " << flagged << " of "
        << p.rows.size() << " rows (flag 2 in the series `flags`)\n";
  }
  if ((last.flags & SUFFUSION_FLAG_FAILED) != 0) out << "failure      a cell has reached its peak strength\n";
}

}  // namespace

void predict_dam(const DamScene& scene, const std::string& params_option, const std::string& run_file,
                 std::ostream& out) {
  const std::string params_file = params_option.empty() ? scene.params_file : params_option;
  const DamParamsFile set = read_dam_params_file(params_file);
  out << "scene        " << scene.name << " (dam)\n"
      << "parameters   " << set.name << " (" << params_file << "): " << set.model.cell_count << " cells, "
      << set.model.point_count << " points\n"
      << "head         " << scene.head_m.x.size() << " readings, " << format_number(scene.duration_s / units::day)
      << " days, an output every " << format_number(scene.output_interval_s / units::day) << " d\n";
  const DamPrediction p = run(scene, set);
  write_run(run_file, scene, set, p);
  print_prediction(set, p, out);
  out << "run file     " << run_file << '\n';
  draw_charts(run_file, scene, set, p, out);
}

}  // namespace suffusion::cli
