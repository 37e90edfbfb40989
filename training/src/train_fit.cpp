#include "suffusion/training/train_fit.hpp"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <ostream>
#include <set>

#include "print_to.hpp"
#include "suffusion/common/bad_input.hpp"
#include "suffusion/git_describe.hpp"
#include "suffusion/training/params_text.hpp"
#include "suffusion/training/run_cases.hpp"

namespace suffusion::training {

namespace {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

// What the fit found, for the parameter file.
struct FitRecord {
  ErosionCalibration calibration;
  Bootstrap bootstrap;
  CaseError fitted, held_out{NAN, NAN}, cross_validation{NAN, NAN};
  std::size_t cases_fitted = 0, cases_held_out = 0;
  std::string fitted_to;
};

double seconds_since(Clock::time_point start) { return std::chrono::duration<double>(Clock::now() - start).count(); }

void write_params(const ErosionLawFitOptions& o, const FitRecord& r) {
  const ThesisErosionParams& p = r.calibration.params;
  std::string notes;
  for (const FittedParameter& f : r.calibration.fitted) {
    if (const char* why = undetermined_because(f.at_bound, f.standard_error)) {
      notes += std::string(notes.empty() ? "" : "; ") + parameter_name(f.parameter) + " " + why +
               ", not determined by the data";
    }
  }
  std::string text = "# Erosion law fitted by `suffusion train fit`; keys and units: configs/README.md.\n"
                     "kind = \"element_params\"\nname = \"" + fs::path(o.out).stem().string() +
                     "\"\ndescription = \"Erosion law fitted to dem_ref suffusion runs\"\n\n[provenance]\n"
                     "source = \"suffusion train fit, " + method_name(o.method) + " (thesis §6.2.3), " + SUFFUSION_GIT_DESCRIBE +
                     "\"\nfitted_to = \"" + r.fitted_to + "\"\nnotes = \"" + notes + "\"\n\n" +
                     erosion_tables(p);
  text += std::string("\n[fit]\nmethod = \"") + method_name(o.method) + "\"\ncreated_utc = \"" + utc_now() + "\"\ngit_describe = \"" +
          SUFFUSION_GIT_DESCRIBE + "\"\ncases_fitted = " + std::to_string(r.cases_fitted) +
          "\ncases_held_out = " + std::to_string(r.cases_held_out) + "\nrms_fitted = " + toml_number(r.fitted.rms) + "\n";
  const auto optional = [&](const char* key, double value) {
    if (std::isfinite(value)) text += std::string(key) + " = " + toml_number(value) + "\n";
  };
  optional("r2_fitted", r.fitted.r_squared);
  optional("rms_held_out", r.held_out.rms);
  optional("r2_held_out", r.held_out.r_squared);
  optional("rms_cross_validation", r.cross_validation.rms);
  text += "peak_stress_ratio = " + toml_number(o.peak_stress_ratio) + "\n";
  text += "bootstrap_resamples = " + std::to_string(r.bootstrap.resamples) + "\nseed = " + std::to_string(o.seed) +
          "\nglobal_starts = " + std::to_string(o.starts) + "\n\n[uncertainty]\n";
  for (std::size_t i = 0; i < r.calibration.fitted.size(); ++i) {
    const FittedParameter& f = r.calibration.fitted[i];
    const double lower = i < r.bootstrap.intervals.size() ? r.bootstrap.intervals[i].lower : NAN;
    const double upper = i < r.bootstrap.intervals.size() ? r.bootstrap.intervals[i].upper : NAN;
    if (std::isfinite(f.standard_error) && std::isfinite(lower) && std::isfinite(upper)) {
      text += std::string(parameter_name(f.parameter)) + " = [" + toml_number(f.standard_error) + ", " +
              toml_number(lower) + ", " + toml_number(upper) + "]\n";
    }
  }
  write_params_file(o.out, text);
}

}  // namespace

const char* method_name(ErosionFitMethod method) { return method == ErosionFitMethod::staged ? "staged" : "joint"; }

const char* fit_erosion_law_to_runs(const ErosionLawFitOptions& o, std::ostream& report, std::ostream& progress_out,
                                    ProgressStyle style) {
  std::vector<ErosionCase> fit_cases, held_cases;
  const std::set<std::string> held(o.hold_out.begin(), o.hold_out.end());
  std::set<std::string> held_found;
  FitRecord record;
  std::vector<RunCase> runs;
  try {
    runs = runs_of(o.inputs, o.peak_stress_ratio);
    std::vector<fs::path> fitted_files;
    for (const RunCase& run : runs) {
      const bool out = held.count(run.erosion.name) != 0;
      (out ? held_cases : fit_cases).push_back(run.erosion);
      if (out) {
        held_found.insert(run.erosion.name);
      } else {
        fitted_files.push_back(run.file);
      }
    }
    record.fitted_to = files_with_checksums(fitted_files);
    print_to(report, "%zu runs of fidelity %lld: %zu fitted, %zu held out\n", runs.size(),
                     static_cast<long long>(runs.front().fidelity), fit_cases.size(), held_cases.size());
  } catch (const std::invalid_argument& error) {
    throw BadInput(error.what());
  }
  for (const std::string& scene : held) {
    if (held_found.count(scene) == 0) throw BadInput("train fit: --hold-out " + scene + " names none of the runs' scenes");
  }
  LeastSquaresSettings settings;
  settings.seed = o.seed;
  settings.global_starts = o.starts;
  const ThesisErosionParams start = thesis_table_6_3_cfd_dem();  // p_ref held at 50 kPa
  std::vector<HeldOutScene> cross;
  Clock::time_point clock = Clock::now();
  try {
    record.calibration = calibrate_erosion_law(fit_cases, o.method, start, settings);
    const double fit_s = seconds_since(clock);
    clock = Clock::now();
    if (o.bootstrap > 0) {
      Progress progress("train fit: bootstrap", o.bootstrap, "resamples", style, progress_out);
      record.bootstrap = bootstrap_erosion_law(fit_cases, o.method, record.calibration, o.bootstrap, o.seed,
                                               settings, [&](std::size_t done, std::size_t) { progress.update(static_cast<double>(done)); });
      progress.finish();
    }
    const double bootstrap_s = seconds_since(clock);
    clock = Clock::now();
    if (o.cross_validation) {
      std::set<std::string> scenes;
      for (const ErosionCase& c : fit_cases) scenes.insert(c.name);
      Progress progress("train fit: leave one scene out", static_cast<double>(scenes.size()), "folds", style, progress_out);
      cross = leave_one_scene_out(fit_cases, o.method, start, settings, [&](std::size_t done, std::size_t) {
        progress.update(static_cast<double>(done));
      });
      progress.finish();
    }
    print_to(report, "fit %.2f s, bootstrap (%d resamples, %d refused) %.2f s, leave-one-scene-out %.2f s\n", fit_s,
                     record.bootstrap.resamples, record.bootstrap.failed, bootstrap_s, seconds_since(clock));
    if (record.bootstrap.failed > 0) {
      print_to(report, "bootstrap: the first resample refused: %s\n", record.bootstrap.first_failure.c_str());
    }
  } catch (const std::invalid_argument& error) {
    throw BadInput(error.what());
  }
  const ErosionCalibration& fit = record.calibration;
  bool usable = true;
  print_to(report, "%-16s %12s %10s %25s  %s\n", "parameter", "value", "s.e.", "bootstrap 95 %", "unit");
  for (std::size_t i = 0; i < fit.fitted.size(); ++i) {
    const FittedParameter& f = fit.fitted[i];
    char interval[64] = "-";
    if (i < record.bootstrap.intervals.size()) {
      std::snprintf(interval, sizeof interval, "[%.4g, %.4g]", record.bootstrap.intervals[i].lower,
                    record.bootstrap.intervals[i].upper);
    }
    print_to(report, "%-16s %12.5g %10.3g %25s  %s%s\n", parameter_name(f.parameter), f.value, f.standard_error,
                     interval, parameter_unit(f.parameter), f.at_bound ? "  AT ITS BOUND" : "");
    usable = usable && !undetermined_because(f.at_bound, f.standard_error);
  }
  record.cases_fitted = fit_cases.size();
  record.cases_held_out = held_cases.size();
  record.fitted = pooled_error(fit.params, fit_cases);
  if (!held_cases.empty()) record.held_out = pooled_error(fit.params, held_cases);
  print_to(report, "rms error of the mass-loss curves: fitted %.4f (R^2 %.3f)", record.fitted.rms, record.fitted.r_squared);
  if (!held_cases.empty()) print_to(report, ", held out %.4f (R^2 %.3f)", record.held_out.rms, record.held_out.r_squared);
  print_to(report, "\n");
  for (const RunCase& run : runs) {
    const CaseError e = case_error(fit.params, run.erosion);
    print_to(report, "  %-8s %-36s rms %.4f  R^2 %6.3f\n", held.count(run.erosion.name) != 0 ? "held out" : "fitted",
                     run.file.filename().string().c_str(), e.rms, e.r_squared);
  }
  if (!cross.empty()) {
    double sum_sq = 0.0;
    print_to(report, "leave one scene out:\n");
    for (const HeldOutScene& s : cross) {
      print_to(report, "  %-22s rms %.4f  R^2 %6.3f\n", s.scene.c_str(), s.error.rms, s.error.r_squared);
      sum_sq += s.error.rms * s.error.rms;
    }
    record.cross_validation.rms = std::sqrt(sum_sq / static_cast<double>(cross.size()));
    print_to(report, "  pooled rms %.4f\n", record.cross_validation.rms);
  }
  if (const char* why = why_not_written(fit.converged, usable, o.accept_bounds)) return why;
  write_params(o, record);
  report << "wrote " << o.out << '\n';
  return nullptr;
}

}  // namespace suffusion::training
