// `suffusion train fit CATALOGUE.csv|RUN.h5... --out PARAMS.toml [--hold-out SCENE,...]
// [--method staged|joint] [--bootstrap N] [--no-cross-validation] [--peak-stress-ratio M_p]
// [--seed N] [--starts K] [--accept-bounds]`: fits the thesis erosion law (Eqs 6.1-6.2) to constant-gradient
// suffusion runs of dem_ref (training/erosion_calibration.hpp), given as sweep catalogues
// (their complete runs) or run files. Reports each parameter with its standard error and
// bootstrap interval, the error of every fitted and held-out run, and the leave-one-scene-out
// error; writes a parameter file (kind = "element_params", SI units) that `suffusion predict`
// reads. A fit with a parameter at its bound, or without a finite standard error, is reported
// and nothing is written (exit 1) unless --accept-bounds says to, and then the file says so.
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <set>

#include "commands.hpp"
#include "params_text.hpp"
#include "suffusion/common/progress.hpp"
#include "suffusion/git_describe.hpp"
#include "suffusion/training/erosion_calibration.hpp"
#include "suffusion/training/run_cases.hpp"
#include "train_fit_critical_state.hpp"

namespace suffusion::cli {

namespace {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

struct TrainFitOptions {
  std::vector<std::string> inputs;
  std::string out;
  std::vector<std::string> hold_out;
  std::string method = "staged";
  int bootstrap = 200;
  bool cross_validation = true;
  double peak_stress_ratio = 0.85;  // HK-CDG's DEM peak stress ratio (thesis §6.2.3)
  unsigned seed = 1;
  int starts = 4;  // global searches of the erosion law's box, seeds seed .. seed + starts - 1
  bool accept_bounds = false;
};

// What the fit found, for the parameter file.
struct FitRecord {
  training::ErosionCalibration calibration;
  training::Bootstrap bootstrap;
  training::CaseError fitted, held_out{NAN, NAN}, cross_validation{NAN, NAN};
  std::size_t cases_fitted = 0, cases_held_out = 0;
  std::string fitted_to;
};

double seconds_since(Clock::time_point start) { return std::chrono::duration<double>(Clock::now() - start).count(); }

void write_params(const TrainFitOptions& o, const FitRecord& r) {
  const ThesisErosionParams& p = r.calibration.params;
  std::string notes;
  for (const training::FittedParameter& f : r.calibration.fitted) {
    if (const char* why = undetermined_because(f.at_bound, f.standard_error)) {
      notes += std::string(notes.empty() ? "" : "; ") + training::parameter_name(f.parameter) + " " + why +
               ", not determined by the data";
    }
  }
  std::string text = "# Erosion law fitted by `suffusion train fit`; keys and units: configs/README.md.\n"
                     "kind = \"element_params\"\nname = \"" + fs::path(o.out).stem().string() +
                     "\"\ndescription = \"Erosion law fitted to dem_ref suffusion runs\"\n\n[provenance]\n"
                     "source = \"suffusion train fit, " + o.method + " (thesis §6.2.3), " + SUFFUSION_GIT_DESCRIBE +
                     "\"\nfitted_to = \"" + r.fitted_to + "\"\nnotes = \"" + notes + "\"\n\n" +
                     erosion_tables(p);
  text += "\n[fit]\nmethod = \"" + o.method + "\"\ncreated_utc = \"" + utc_now() + "\"\ngit_describe = \"" +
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
    const training::FittedParameter& f = r.calibration.fitted[i];
    const double lower = i < r.bootstrap.intervals.size() ? r.bootstrap.intervals[i].lower : NAN;
    const double upper = i < r.bootstrap.intervals.size() ? r.bootstrap.intervals[i].upper : NAN;
    if (std::isfinite(f.standard_error) && std::isfinite(lower) && std::isfinite(upper)) {
      text += std::string(training::parameter_name(f.parameter)) + " = [" + toml_number(f.standard_error) + ", " +
              toml_number(lower) + ", " + toml_number(upper) + "]\n";
    }
  }
  write_params_file(o.out, text);
}

int train_fit(const TrainFitOptions& o) {
  if (o.method != "staged" && o.method != "joint") throw BadInput("train fit: --method must be staged or joint");
  if (o.out.size() < 5 || o.out.compare(o.out.size() - 5, 5, ".toml") != 0) throw BadInput("train fit: --out must end in .toml");
  const training::ErosionFitMethod method =
      o.method == "staged" ? training::ErosionFitMethod::staged : training::ErosionFitMethod::joint;
  std::vector<training::ErosionCase> fit_cases, held_cases;
  const std::set<std::string> held(o.hold_out.begin(), o.hold_out.end());
  std::set<std::string> held_found;
  FitRecord record;
  std::vector<training::RunCase> runs;
  try {
    runs = training::runs_of(o.inputs, o.peak_stress_ratio);
    std::vector<fs::path> fitted_files;
    for (const training::RunCase& run : runs) {
      const bool out = held.count(run.erosion.name) != 0;
      (out ? held_cases : fit_cases).push_back(run.erosion);
      if (out) {
        held_found.insert(run.erosion.name);
      } else {
        fitted_files.push_back(run.file);
      }
    }
    record.fitted_to = files_with_checksums(fitted_files);
    std::printf("%zu runs of fidelity %lld: %zu fitted, %zu held out\n", runs.size(),
                static_cast<long long>(runs.front().fidelity), fit_cases.size(), held_cases.size());
  } catch (const std::invalid_argument& error) {
    throw BadInput(error.what());
  }
  for (const std::string& scene : held) {
    if (held_found.count(scene) == 0) throw BadInput("train fit: --hold-out " + scene + " names none of the runs' scenes");
  }
  training::LeastSquaresSettings settings;
  settings.seed = o.seed;
  settings.global_starts = o.starts;
  const ThesisErosionParams start = thesis_table_6_3_cfd_dem();  // p_ref held at 50 kPa
  std::vector<training::HeldOutScene> cross;
  Clock::time_point clock = Clock::now();
  try {
    record.calibration = training::calibrate_erosion_law(fit_cases, method, start, settings);
    const double fit_s = seconds_since(clock);
    clock = Clock::now();
    const ProgressStyle style = progress_style_for_stderr(false);
    if (o.bootstrap > 0) {
      Progress progress("train fit: bootstrap", o.bootstrap, "resamples", style, std::cerr);
      record.bootstrap = training::bootstrap_erosion_law(fit_cases, method, record.calibration, o.bootstrap, o.seed,
                                                         settings, [&](std::size_t done, std::size_t) { progress.update(static_cast<double>(done)); });
      progress.finish();
    }
    const double bootstrap_s = seconds_since(clock);
    clock = Clock::now();
    if (o.cross_validation) {
      std::set<std::string> scenes;
      for (const training::ErosionCase& c : fit_cases) scenes.insert(c.name);
      Progress progress("train fit: leave one scene out", static_cast<double>(scenes.size()), "folds", style, std::cerr);
      cross = training::leave_one_scene_out(fit_cases, method, start, settings, [&](std::size_t done, std::size_t) {
        progress.update(static_cast<double>(done));
      });
      progress.finish();
    }
    std::printf("fit %.2f s, bootstrap (%d resamples, %d refused) %.2f s, leave-one-scene-out %.2f s\n", fit_s,
                record.bootstrap.resamples, record.bootstrap.failed, bootstrap_s, seconds_since(clock));
    if (record.bootstrap.failed > 0) {
      std::printf("bootstrap: the first resample refused: %s\n", record.bootstrap.first_failure.c_str());
    }
  } catch (const std::invalid_argument& error) {
    throw BadInput(error.what());
  }
  const training::ErosionCalibration& fit = record.calibration;
  bool usable = true;
  std::printf("%-16s %12s %10s %25s  %s\n", "parameter", "value", "s.e.", "bootstrap 95 %", "unit");
  for (std::size_t i = 0; i < fit.fitted.size(); ++i) {
    const training::FittedParameter& f = fit.fitted[i];
    char interval[64] = "-";
    if (i < record.bootstrap.intervals.size()) {
      std::snprintf(interval, sizeof interval, "[%.4g, %.4g]", record.bootstrap.intervals[i].lower,
                    record.bootstrap.intervals[i].upper);
    }
    std::printf("%-16s %12.5g %10.3g %25s  %s%s\n", training::parameter_name(f.parameter), f.value, f.standard_error,
                interval, training::parameter_unit(f.parameter), f.at_bound ? "  AT ITS BOUND" : "");
    usable = usable && !undetermined_because(f.at_bound, f.standard_error);
  }
  record.cases_fitted = fit_cases.size();
  record.cases_held_out = held_cases.size();
  record.fitted = training::pooled_error(fit.params, fit_cases);
  if (!held_cases.empty()) record.held_out = training::pooled_error(fit.params, held_cases);
  std::printf("rms error of the mass-loss curves: fitted %.4f (R^2 %.3f)", record.fitted.rms, record.fitted.r_squared);
  if (!held_cases.empty()) std::printf(", held out %.4f (R^2 %.3f)", record.held_out.rms, record.held_out.r_squared);
  std::printf("\n");
  for (const training::RunCase& run : runs) {
    const training::CaseError e = training::case_error(fit.params, run.erosion);
    std::printf("  %-8s %-36s rms %.4f  R^2 %6.3f\n", held.count(run.erosion.name) != 0 ? "held out" : "fitted",
                run.file.filename().string().c_str(), e.rms, e.r_squared);
  }
  if (!cross.empty()) {
    double sum_sq = 0.0;
    std::printf("leave one scene out:\n");
    for (const training::HeldOutScene& s : cross) {
      std::printf("  %-22s rms %.4f  R^2 %6.3f\n", s.scene.c_str(), s.error.rms, s.error.r_squared);
      sum_sq += s.error.rms * s.error.rms;
    }
    record.cross_validation.rms = std::sqrt(sum_sq / static_cast<double>(cross.size()));
    std::printf("  pooled rms %.4f\n", record.cross_validation.rms);
  }
  if (!may_write_fit(fit.converged, usable, o.accept_bounds)) return exit_run_failed;
  write_params(o, record);
  std::cout << "wrote " << o.out << '\n';
  return exit_ok;
}

}  // namespace

void add_train_fit(CLI::App& train, int& exit_code) {
  auto* fit = train.add_subcommand("fit", "fit the erosion law (thesis Eqs 6.1-6.2) to constant-gradient suffusion runs, "
                                          "or the critical-state model (Eqs 6.31-6.40) to drained triaxial runs");
  auto o = std::make_shared<TrainFitOptions>();
  auto model = std::make_shared<std::string>("erosion-law");
  auto base = std::make_shared<std::string>();
  auto curves = std::make_shared<std::string>();
  fit->add_option("runs", o->inputs, "sweep catalogues (.csv, their complete runs) or dem_ref run files (.h5)")
      ->required()
      ->check(CLI::ExistingFile);
  fit->add_option("--model", *model, "erosion-law (suffusion runs; default) or critical-state (drained triaxial runs)")
      ->check(CLI::IsMember({"erosion-law", "critical-state"}));
  fit->add_option("--base", *base,
                  "critical-state: the parameter file whose erosion law the written set keeps (default thesis Table 6.4)")
      ->check(CLI::ExistingFile);
  fit->add_option("--curves", *curves,
                  "critical-state: folder for the runs' and the fitted model's curves (triaxial-curves.csv; "
                  "triaxial-stress-PkPa.png and triaxial-volume-PkPa.png per confining stress P)");
  fit->add_option("-o,--out", o->out, "parameter file to write (.toml)")->required();
  fit->add_option("--hold-out", o->hold_out, "scenes left out of the fit and scored after it")->delimiter(',');
  fit->add_option("--method", o->method, "staged (Eq 6.2 to final losses, then Eq 6.1; the thesis') or joint");
  fit->add_option("--bootstrap", o->bootstrap, "resamples over scenes for the intervals (default 200; 0: none)")
      ->check(CLI::Range(0, 100000));
  fit->add_flag("!--no-cross-validation", o->cross_validation,
                "skip the leave-one-scene-out error (critical-state: leave-one-run-out)");
  fit->add_option("--peak-stress-ratio", o->peak_stress_ratio, "M_p of Eq 6.2 (default 0.85, HK-CDG)")
      ->check(CLI::Range(0.01, 10.0));
  fit->add_option("--seed", o->seed, "of the global search and the bootstrap (default 1)");
  fit->add_option("--starts", o->starts,
                  "erosion law: global searches, from seeds seed, seed + 1, ..., each polished locally; the lowest "
                  "sum of squares is kept (default 4)")
      ->check(CLI::Range(1, 100));
  fit->add_flag("--accept-bounds", o->accept_bounds,
                "write the parameter file even when a parameter ends at its bound (noted in the file)");
  fit->footer("Example: suffusion train fit runs/sweeps/table6-2-fidelity4/table6-2-fidelity4.csv "
              "--hold-out hk-table6-2-02,hk-table6-2-06,hk-table6-2-09 -o configs/params/hk_cdg_dem_fidelity4.toml\n"
              "         suffusion train fit --model critical-state runs/triaxial/*.h5 --base "
              "configs/params/hk_cdg_dem_fidelity4.toml -o fitted.toml --curves docs/figures/fitted");
  fit->callback([o, model, base, curves, &exit_code] {
    if (*model == "erosion-law") {
      if (!base->empty()) throw BadInput("train fit: --base is for --model critical-state");
      if (!curves->empty()) throw BadInput("train fit: --curves is for --model critical-state");
      exit_code = train_fit(*o);
      return;
    }
    exit_code = train_fit_critical_state(
        {o->inputs, o->out, *base, *curves, o->hold_out, o->seed, o->accept_bounds, o->cross_validation});
  });
}

}  // namespace suffusion::cli
