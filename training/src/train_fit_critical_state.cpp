#include "suffusion/training/train_fit_critical_state.hpp"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <ostream>
#include <set>

#include "print_to.hpp"
#include "suffusion/common/bad_input.hpp"
#include "suffusion/git_describe.hpp"
#include "suffusion/training/chart.hpp"
#include "suffusion/training/critical_state_fit.hpp"
#include "suffusion/training/params_text.hpp"
#include "suffusion/training/run_cases.hpp"

namespace suffusion::training {

namespace {

// Squared errors of a case's curves summed, and their count: q over p'0, and eps_v.
struct CurveErrors {
  double stress_ratio = 0.0, volumetric_strain = 0.0;
  std::size_t points = 0;
  double rms_stress_ratio() const { return std::sqrt(stress_ratio / static_cast<double>(points)); }
  double rms_volumetric_strain() const { return std::sqrt(volumetric_strain / static_cast<double>(points)); }
  CurveErrors& operator+=(const CurveErrors& o) {
    stress_ratio += o.stress_ratio;
    volumetric_strain += o.volumetric_strain;
    points += o.points;
    return *this;
  }
};

CurveErrors curve_errors(const CriticalStateParams& params, const TriaxialCase& c) {
  const TriaxialPrediction m = predict_triaxial(params, c);
  CurveErrors e;
  for (std::size_t k = 0; k < c.axial_strain.size(); ++k) {
    e.stress_ratio += std::pow((m.deviatoric_stress_Pa[k] - c.deviatoric_stress_Pa[k]) / c.initial.mean_stress_Pa, 2);
    e.volumetric_strain += std::pow(m.volumetric_strain[k] - c.volumetric_strain[k], 2);
  }
  e.points = c.axial_strain.size();
  return e;
}

// Prints each case's errors to `report`; returns them pooled.
CurveErrors print_errors(std::ostream& report, const char* role, const CriticalStateParams& params,
                         const std::vector<TriaxialCase>& cases) {
  CurveErrors pooled;
  for (const TriaxialCase& c : cases) {
    const CurveErrors e = curve_errors(params, c);
    print_to(report, "  %-8s %-22s e0 %.3f p'0 %6.1f kPa: rms q/p'0 %.4f, rms eps_v %.5f\n", role, c.name.c_str(),
                     c.initial.void_ratio, c.initial.mean_stress_Pa / 1e3, e.rms_stress_ratio(), e.rms_volumetric_strain());
    pooled += e;
  }
  return pooled;
}

// The runs' curves and the fitted model's, as CSV and, per confining stress, a chart of q/p'0
// and one of eps_v against eps_a (a run's marks and its model line share a colour).
void write_curves(const std::string& dir, const CriticalStateParams& params,
                  const std::vector<TriaxialCase>& fitted, const std::vector<TriaxialCase>& held) {
  std::filesystem::create_directories(dir);
  std::ofstream csv(std::filesystem::path(dir) / "triaxial-curves.csv");
  csv << "run,role,mean_stress_kPa,axial_strain,q_over_p0_dem,q_over_p0_model,volumetric_strain_dem,"
         "volumetric_strain_model\n";
  std::map<long, std::pair<Chart, Chart>> charts;  // by p'0 in kPa
  for (const auto* group : {&fitted, &held}) {
    for (const TriaxialCase& c : *group) {
      const long kPa = std::lround(c.initial.mean_stress_Pa / 1e3);
      auto& [stress, volume] = charts[kPa];
      if (stress.series.empty()) {
        stress.title = volume.title = "drained triaxial at p'0 = " + std::to_string(kPa) +
                                      " kPa: dem_ref (marks) and the fitted model (lines)";
        stress.x_label = volume.x_label = "axial strain [-]";
        stress.y_label = "q / p'0 [-]";
        volume.y_label = "volumetric strain (compaction > 0) [-]";
        volume.key_position = "bottom left";
      }
      const int colour = static_cast<int>(stress.series.size() / 2) + 1;
      const TriaxialPrediction m = predict_triaxial(params, c);
      char name[120];
      std::snprintf(name, sizeof name, "%s, e0 %.3f%s", c.name.c_str(), c.initial.void_ratio,
                    group == &held ? " (held out)" : "");
      ChartSeries q_dem{name, c.axial_strain, {}, true, colour}, q_model{"", c.axial_strain, {}, false, colour};
      ChartSeries v_dem = q_dem, v_model = q_model;
      for (std::size_t k = 0; k < c.axial_strain.size(); ++k) {
        q_dem.y.push_back(c.deviatoric_stress_Pa[k] / c.initial.mean_stress_Pa);
        q_model.y.push_back(m.deviatoric_stress_Pa[k] / c.initial.mean_stress_Pa);
        v_dem.y.push_back(c.volumetric_strain[k]);
        v_model.y.push_back(m.volumetric_strain[k]);
        csv << c.name << ',' << (group == &held ? "held out" : "fitted") << ',' << kPa << ',' << c.axial_strain[k]
            << ',' << q_dem.y.back() << ',' << q_model.y.back() << ',' << v_dem.y.back() << ',' << v_model.y.back()
            << '\n';
      }
      stress.series.push_back(std::move(q_dem));
      stress.series.push_back(std::move(q_model));
      volume.series.push_back(std::move(v_dem));
      volume.series.push_back(std::move(v_model));
    }
  }
  for (const auto& [kPa, pair] : charts) {
    const std::string suffix = "-" + std::to_string(kPa) + "kPa.png";
    draw_png(pair.first, (std::filesystem::path(dir) / ("triaxial-stress" + suffix)).string());
    draw_png(pair.second, (std::filesystem::path(dir) / ("triaxial-volume" + suffix)).string());
  }
}

}  // namespace

const char* fit_critical_state_to_runs(const CriticalStateFitOptions& o, std::ostream& report, std::ostream& progress) {
  const ElementParamsFile& base = o.base;
  const std::set<std::string> held(o.hold_out.begin(), o.hold_out.end());
  std::vector<TriaxialCase> fit_cases, held_cases;
  std::vector<std::filesystem::path> files, fitted_files;
  try {
    files = run_files_of(o.runs);
  } catch (const std::invalid_argument& error) {
    throw BadInput(error.what());
  }
  for (const std::filesystem::path& file : files) {
    TriaxialCase c;
    try {
      c = triaxial_case_from_run(file);
    } catch (const std::invalid_argument& error) {
      throw BadInput(error.what());
    }
    const bool out = held.count(c.name) != 0;
    (out ? held_cases : fit_cases).push_back(c);
    if (!out) fitted_files.push_back(file);
  }
  const std::string fitted_to = files_with_checksums(fitted_files);
  LeastSquaresSettings settings;
  settings.seed = o.seed;
  const auto start = std::chrono::steady_clock::now();
  CriticalStateFit fit;
  try {
    fit = fit_critical_state(fit_cases, base.soil, settings);
  } catch (const std::invalid_argument& error) {
    throw BadInput(error.what());
  }
  print_to(report, "%zu triaxial runs fitted, %zu held out (fit %.1f s)\n", fit_cases.size(), held_cases.size(),
                   std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
  bool usable = true;
  std::string notes = "standard errors:";
  for (const FittedCriticalStateParameter& f : fit.fitted) {
    print_to(report, "%-9s %12.5g +- %-10.3g %-4s bounds [%g, %g]%s\n", parameter_name(f.parameter), f.value,
                     f.standard_error, parameter_unit(f.parameter), f.lower, f.upper, f.at_bound ? "  AT ITS BOUND" : "");
    const char* why = undetermined_because(f.at_bound, f.standard_error);
    usable = usable && !why;
    char entry[160];
    std::snprintf(entry, sizeof entry, " %s %.3g %s%s%s%s;", parameter_name(f.parameter), f.standard_error,
                  parameter_unit(f.parameter), why ? " (" : "", why ? why : "",
                  why ? ", not determined by the data)" : "");
    notes += entry;
  }
  print_to(report, "rms of the fitted curves: q/p'0 %.4f, eps_v %.5f\n", fit.rms_stress_ratio, fit.rms_volumetric_strain);
  print_errors(report, "fitted", fit.params, fit_cases);
  const CurveErrors held_out = print_errors(report, "held out", fit.params, held_cases);
  // Leave one run out: each fitted run predicted by a local refit to the others from the full
  // optimum (the global search would only find the same basin again).
  CurveErrors left_out;
  if (o.cross_validation && fit_cases.size() > 1) {
    LeastSquaresSettings local = settings;
    local.global_evaluations = 0;
    for (std::size_t k = 0; k < fit_cases.size(); ++k) {
      std::vector<TriaxialCase> others = fit_cases;
      others.erase(others.begin() + static_cast<std::ptrdiff_t>(k));
      left_out += curve_errors(fit_critical_state(others, fit.params, local).params, fit_cases[k]);
      print_to(progress, "leave one run out: %zu of %zu\n", k + 1, fit_cases.size());
    }
    print_to(report, "leave one run out: rms q/p'0 %.4f, eps_v %.5f\n", left_out.rms_stress_ratio(),
                     left_out.rms_volumetric_strain());
  }
  if (!o.curves_dir.empty()) write_curves(o.curves_dir, fit.params, fit_cases, held_cases);
  if (const char* why = why_not_written(fit.converged, usable, o.accept_bounds)) return why;
  char metrics[200];
  std::snprintf(metrics, sizeof metrics, " rms of the %zu fitted runs' curves q/p'0 %.4f, eps_v %.5f", fit_cases.size(),
                fit.rms_stress_ratio, fit.rms_volumetric_strain);
  notes += metrics;
  if (left_out.points > 0) {
    std::snprintf(metrics, sizeof metrics, "; leaving each fitted run out: q/p'0 %.4f, eps_v %.5f",
                  left_out.rms_stress_ratio(), left_out.rms_volumetric_strain());
    notes += metrics;
  }
  if (held_out.points > 0) {
    std::snprintf(metrics, sizeof metrics, "; of the %zu held out: q/p'0 %.4f, eps_v %.5f", held_cases.size(),
                  held_out.rms_stress_ratio(), held_out.rms_volumetric_strain());
    notes += metrics;
  }
  const std::string created_utc = utc_now();
  const std::string text =
      "# Critical-state model fitted by `suffusion train fit --model critical-state` (" + created_utc +
      "); keys and units: configs/README.md.\nkind = \"element_params\"\nname = \"" +
      std::filesystem::path(o.out).stem().string() +
      "\"\ndescription = \"Critical-state model fitted to dem_ref drained triaxial runs; erosion law of " + base.name +
      "\"\n\n[provenance]\nsource = \"suffusion train fit --model critical-state, " + SUFFUSION_GIT_DESCRIBE +
      "; erosion law: " + base.source + "\"\nfitted_to = \"" + fitted_to + "\"\nnotes = \"" + notes + "\"\n\n" +
      erosion_tables(base.erosion) + "\n" + critical_state_table(fit.params) +
      "\n[fit]\nmethod = \"critical_state\"\ncreated_utc = \"" + created_utc + "\"\ngit_describe = \"" +
      SUFFUSION_GIT_DESCRIBE + "\"\ncases_fitted = " + std::to_string(fit_cases.size()) +
      "\ncases_held_out = " + std::to_string(held_cases.size()) + "\n";
  write_params_file(o.out, text);
  report << "wrote " << o.out << '\n';
  return nullptr;
}

}  // namespace suffusion::training
