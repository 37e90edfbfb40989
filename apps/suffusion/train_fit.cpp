// `suffusion train fit CATALOGUE.csv|RUN.h5... --out PARAMS.toml [--model erosion-law|critical-state]
// [--hold-out SCENE,...] [--method staged|joint] [--bootstrap N] [--no-cross-validation]
// [--peak-stress-ratio M_p] [--seed N] [--starts K] [--accept-bounds] [--base P.toml] [--curves DIR]`:
// the options of the fits in training/ (train_fit.hpp: the erosion law to suffusion runs;
// train_fit_critical_state.hpp: the critical-state model to drained triaxial runs). A fit that
// may not be written is reported and exits 1.
#include <iostream>
#include <memory>

#include "commands.hpp"
#include "suffusion/common/progress.hpp"
#include "suffusion/training/element_run.hpp"
#include "suffusion/training/train_fit.hpp"
#include "suffusion/training/train_fit_critical_state.hpp"

namespace suffusion::cli {

namespace {

void check_params_out(const std::string& out) {
  if (out.size() < 5 || out.compare(out.size() - 5, 5, ".toml") != 0) throw BadInput("train fit: --out must end in .toml");
}

// exit_ok once the fit is written; else says why not and exit_run_failed.
int exit_for(const char* why_not_written) {
  if (why_not_written == nullptr) return exit_ok;
  std::cerr << "suffusion: " << why_not_written << '\n';
  return exit_run_failed;
}

}  // namespace

void add_train_fit(CLI::App& train, int& exit_code) {
  auto* fit = train.add_subcommand("fit", "fit the erosion law (thesis Eqs 6.1-6.2) to constant-gradient suffusion runs, "
                                          "or the critical-state model (Eqs 6.31-6.40) to drained triaxial runs");
  auto o = std::make_shared<training::ErosionLawFitOptions>();
  auto method = std::make_shared<std::string>("staged");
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
  fit->add_option("--method", *method, "staged (Eq 6.2 to final losses, then Eq 6.1; the thesis') or joint");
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
  fit->callback([o, method, model, base, curves, &exit_code] {
    if (*model == "erosion-law") {
      if (!base->empty()) throw BadInput("train fit: --base is for --model critical-state");
      if (!curves->empty()) throw BadInput("train fit: --curves is for --model critical-state");
      if (*method != "staged" && *method != "joint") throw BadInput("train fit: --method must be staged or joint");
      check_params_out(o->out);
      o->method = *method == "staged" ? training::ErosionFitMethod::staged : training::ErosionFitMethod::joint;
      exit_code = exit_for(training::fit_erosion_law_to_runs(*o, std::cout, std::cerr, progress_style_for_stderr(false)));
      return;
    }
    check_params_out(o->out);
    exit_code = exit_for(training::fit_critical_state_to_runs(
        {o->inputs, o->out, training::load_params(*base, ElementScene{}), *curves, o->hold_out, o->seed,
         o->accept_bounds, o->cross_validation},
        std::cout, std::cerr));
  });
}

}  // namespace suffusion::cli
