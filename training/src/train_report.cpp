#include "suffusion/training/train_report.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <ostream>

#include "print_to.hpp"
#include "suffusion/common/bad_input.hpp"
#include "suffusion/element_files/element_params_file.hpp"
#include "suffusion/training/chart.hpp"
#include "suffusion/training/erosion_calibration.hpp"
#include "suffusion/training/run_cases.hpp"

namespace suffusion::training {

namespace {

namespace fs = std::filesystem;

// One point of the speed-versus-accuracy chart.
struct LevelPoint {
  std::string level, scene;
  std::int64_t seed = 0;
  double wall_s = 0.0, rms = 0.0;
};

// `run`'s mass-loss curve at the reference's times within both runs' spans (linear
// interpolation), against the reference's: rms difference.
double curve_difference(const ErosionCase& run, const ErosionCase& reference) {
  double sum = 0.0;
  std::size_t count = 0;
  for (std::size_t k = 0; k < reference.time_s.size(); ++k) {
    const double t = reference.time_s[k];
    if (t > run.time_s.back()) break;
    const auto above = std::lower_bound(run.time_s.begin(), run.time_s.end(), t);
    const std::size_t j = static_cast<std::size_t>(above - run.time_s.begin());
    double m = run.mass_loss[j];
    if (j > 0 && run.time_s[j] > t) {
      const double w = (t - run.time_s[j - 1]) / (run.time_s[j] - run.time_s[j - 1]);
      m = run.mass_loss[j - 1] + w * (run.mass_loss[j] - run.mass_loss[j - 1]);
    }
    sum += (m - reference.mass_loss[k]) * (m - reference.mass_loss[k]);
    ++count;
  }
  return count > 0 ? std::sqrt(sum / static_cast<double>(count)) : NAN;
}

// Wall time of the predictor answering one case: the law's curve at the case's times.
double predictor_wall_s(const ThesisErosionParams& params, const ErosionCase& c) {
  using Clock = std::chrono::steady_clock;
  const Clock::time_point start = Clock::now();
  int repeats = 0;
  double sink = 0.0;
  do {
    sink += predicted_mass_loss(params, c).back();
    ++repeats;
  } while (Clock::now() - start < std::chrono::milliseconds(20));
  const double seconds = std::chrono::duration<double>(Clock::now() - start).count();
  return std::isfinite(sink) ? seconds / repeats : NAN;
}

std::string safe_name(std::string scene) {
  for (char& c : scene) c = std::isalnum(static_cast<unsigned char>(c)) || c == '-' || c == '_' ? c : '_';
  return scene;
}

std::map<std::string, std::vector<const RunCase*>> by_scene(const std::vector<RunCase>& runs) {
  std::map<std::string, std::vector<const RunCase*>> scenes;
  for (const RunCase& r : runs) scenes[r.erosion.name].push_back(&r);
  for (auto& [scene, list] : scenes) {
    std::sort(list.begin(), list.end(), [](const RunCase* a, const RunCase* b) { return a->seed < b->seed; });
  }
  return scenes;
}

std::string parameter_rows(const config::SceneTable& table, const ThesisErosionParams& fitted) {
  const ThesisErosionParams thesis = thesis_table_6_3_cfd_dem();
  std::string text = "| parameter | fitted | s.e. | bootstrap 95 % | thesis Table 6.3 | unit |\n|---|---|---|---|---|---|\n";
  char line[300];
  for (int k = 0; k <= static_cast<int>(ErosionParameter::b_e); ++k) {
    const auto p = static_cast<ErosionParameter>(k);
    const std::string key = std::string("uncertainty.") + parameter_name(p);
    std::string se = "-", interval = "-";
    if (table.given(key)) {
      const std::vector<double>& u = table.reals(key);
      std::snprintf(line, sizeof line, "%.3g", u[0]);
      se = line;
      std::snprintf(line, sizeof line, "%.4g to %.4g", u[1], u[2]);
      interval = line;
    }
    std::snprintf(line, sizeof line, "| %s | %.4g | %s | %s | %.4g | %s |\n", parameter_name(p),
                  parameter_value(fitted, p), se.c_str(), interval.c_str(), parameter_value(thesis, p),
                  parameter_unit(p));
    text += line;
  }
  return text;
}

}  // namespace

void write_train_report(const TrainReportOptions& o, const config::SceneTable& table, std::ostream& report,
                        std::ostream& warnings) {
  const ElementParamsFile set = make_element_params(table);
  const double peak = table.given("fit.peak_stress_ratio") ? table.real("fit.peak_stress_ratio") : thesis_table_6_3_peak_stress_ratio;
  const std::string fitted_to = table.text("provenance.fitted_to");
  std::vector<RunCase> runs, compared;
  try {
    runs = runs_of(o.inputs, peak);
    for (const std::string& c : o.compare) {
      const std::vector<RunCase> more = runs_of({c}, peak);
      compared.insert(compared.end(), more.begin(), more.end());
    }
  } catch (const std::invalid_argument& error) {
    throw BadInput(error.what());
  }
  const auto was_fitted = [&](const RunCase& r) { return fitted_to.find(r.file.filename().string() + " (") != std::string::npos; };
  fs::create_directories(o.out_dir);

  std::string errors = "| scene | seed | role | rms | R^2 |\n|---|---|---|---|---|\n";
  std::vector<ErosionCase> fitted_cases, held_cases;
  std::ofstream curves(fs::path(o.out_dir) / "curves.csv");
  curves << "scene,seed,role,t [s],reference [-],fitted law [-]\n";
  char line[300];
  const auto scenes = by_scene(runs);
  for (const auto& [scene, list] : scenes) {
    Chart chart{scene + ": mass loss, reference runs and the fitted law", "time from the test's start [s]",
                "mass loss [fraction of the fines]", false, false, {}, "bottom right"};
    for (const RunCase* r : list) {
      const bool fitted = was_fitted(*r);
      (fitted ? fitted_cases : held_cases).push_back(r->erosion);
      const CaseError e = case_error(set.erosion, r->erosion);
      std::snprintf(line, sizeof line, "| %s | %lld | %s | %.4f | %.3f |\n", scene.c_str(), static_cast<long long>(r->seed),
                    fitted ? "fitted" : "held out", e.rms, e.r_squared);
      errors += line;
      const std::vector<double> law = predicted_mass_loss(set.erosion, r->erosion);
      for (std::size_t k = 0; k < law.size(); ++k) {
        curves << scene << ',' << r->seed << ',' << (fitted ? "fitted" : "held out") << ',' << r->erosion.time_s[k] << ','
               << r->erosion.mass_loss[k] << ',' << law[k] << '\n';
      }
      chart.series.push_back({"run, seed " + std::to_string(r->seed) + (fitted ? " (fitted)" : " (held out)"),
                              r->erosion.time_s, r->erosion.mass_loss, true});
      if (r == list.front()) chart.series.push_back({"fitted law", r->erosion.time_s, law, false});
    }
    draw_png(chart, (fs::path(o.out_dir) / ("curves-" + safe_name(scene) + ".png")).string());
  }
  if (held_cases.empty()) warnings << "train report: every run was fitted; the speed-versus-accuracy chart needs held-out runs\n";

  // Speed against accuracy on the held-out scenes.
  std::vector<LevelPoint> points;
  const auto other_scenes = by_scene(compared);
  for (const auto& [scene, list] : scenes) {
    if (was_fitted(*list.front())) continue;
    const RunCase& reference = *list.front();
    points.push_back({"predictor (fitted law)", scene, reference.seed, predictor_wall_s(set.erosion, reference.erosion),
                      case_error(set.erosion, reference.erosion).rms});
    for (std::size_t k = 1; k < list.size(); ++k) {
      points.push_back({"dem_ref fidelity " + std::to_string(list[k]->fidelity) + " (other seeds)", scene, list[k]->seed,
                        list[k]->wall_s, curve_difference(list[k]->erosion, reference.erosion)});
    }
    const auto other = other_scenes.find(scene);
    if (other == other_scenes.end()) continue;
    for (const RunCase* r : other->second) {
      points.push_back({"dem_ref fidelity " + std::to_string(r->fidelity), scene, r->seed, r->wall_s,
                        curve_difference(r->erosion, reference.erosion)});
    }
  }
  std::ofstream csv(fs::path(o.out_dir) / "speed_accuracy.csv");
  csv << "level,scene,seed,wall_time_per_case [s],rms_error [-]\n";
  std::map<std::string, ChartSeries> series;
  for (const LevelPoint& p : points) {
    csv << p.level << ',' << p.scene << ',' << p.seed << ',' << p.wall_s << ',' << p.rms << '\n';
    ChartSeries& s = series[p.level];
    s.title = p.level;
    s.points = true;
    s.x.push_back(p.wall_s);
    s.y.push_back(p.rms);
  }
  std::string levels = "| model level | cases | median wall time per case [s] | median rms error | max rms error |\n|---|---|---|---|---|\n";
  Chart chart{"Speed against accuracy on the held-out scenes (reference: fidelity " + std::to_string(runs.front().fidelity) +
                  ", lowest seed)",
              "wall time per case [s]", "rms error of the mass-loss curve [fraction of the fines]", true, true, {}};
  for (auto& [level, s] : series) {
    std::vector<double> wall = s.x, rms = s.y;
    std::sort(wall.begin(), wall.end());
    std::sort(rms.begin(), rms.end());
    std::snprintf(line, sizeof line, "| %s | %zu | %.3g | %.4f | %.4f |\n", level.c_str(), wall.size(), wall[wall.size() / 2],
                  rms[rms.size() / 2], rms.back());
    levels += line;
    chart.series.push_back(s);
  }
  if (!chart.series.empty()) draw_png(chart, (fs::path(o.out_dir) / "speed_accuracy.png").string());

  const CaseError fit_error = pooled_error(set.erosion, fitted_cases);
  const CaseError held_error = pooled_error(set.erosion, held_cases);
  std::ofstream md(fs::path(o.out_dir) / "report.md");
  md << "# Validation of " << set.name << "\n\nGenerated by `suffusion train report " << o.params_file;
  for (const std::string& i : o.inputs) md << ' ' << i;
  for (const std::string& c : o.compare) md << " --compare " << c;
  md << "`.\n\nSource: " << set.source << ". Runs of fidelity " << runs.front().fidelity << ": " << fitted_cases.size()
     << " fitted, " << held_cases.size() << " held out.\n\n## Parameters (SI)\n\n"
     << parameter_rows(table, set.erosion);
  std::snprintf(line, sizeof line, "\n## Errors of the mass-loss curves\n\nPooled: fitted rms %.4f (R^2 %.3f), held out rms %.4f (R^2 %.3f).\n\n",
                fit_error.rms, fit_error.r_squared, held_error.rms, held_error.r_squared);
  md << line << errors << "\nCurves: `curves-SCENE.png`, data `curves.csv`.\n\n## Speed against accuracy (held-out scenes)\n\n"
     << levels << "\nChart `speed_accuracy.png`, data `speed_accuracy.csv`.\n";
  report << "report       " << (fs::path(o.out_dir) / "report.md").string() << '\n' << levels;
  print_to(report, "fitted rms %.4f (R^2 %.3f), held out rms %.4f (R^2 %.3f)\n", fit_error.rms, fit_error.r_squared,
                   held_error.rms, held_error.r_squared);
}

}  // namespace suffusion::training
