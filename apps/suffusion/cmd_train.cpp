// `suffusion train fit RUN.h5... --out PARAMS.toml [--hold-out SCENE,...] [--method staged|joint]
// [--peak-stress-ratio M_p] [--seed N] [--accept-bounds]`: fits the thesis erosion law (Eqs 6.1-6.2) to
// constant-gradient suffusion runs of dem_ref (training/erosion_fit.hpp), reports each
// parameter with its standard error and the errors on the fitted and the held-out runs, and
// writes a parameter file (kind = "element_params", SI units) that `suffusion predict -p` reads.
// A fit with a parameter at its bound, or without a finite standard error, is reported and
// nothing is written (exit 1) unless --accept-bounds says to, and then the file says so.
#include <chrono>
#include <cmath>
#include <cstdio>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <set>

#include "commands.hpp"
#include "suffusion/common/atomic_file.hpp"
#include "suffusion/git_describe.hpp"
#include "suffusion/training/run_cases.hpp"

namespace suffusion::cli {

namespace {

struct TrainFitOptions {
  std::vector<std::string> runs;
  std::string out;
  std::vector<std::string> hold_out;
  std::string method = "staged";
  double peak_stress_ratio = 0.85;  // HK-CDG's DEM peak stress ratio (thesis §6.2.3)
  unsigned seed = 1;
  bool accept_bounds = false;
};

// FNV-1a over the file's bytes: names the exact run files a parameter set came from.
std::uint64_t file_checksum(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  std::uint64_t hash = 1469598103934665603ull;
  char byte = 0;
  while (in.get(byte)) hash = (hash ^ static_cast<unsigned char>(byte)) * 1099511628211ull;
  return hash;
}

double rms_error(const training::ErosionCase& c, const ThesisErosionParams& params) {
  const std::vector<double> m = training::predicted_mass_loss(params, c);
  double sum = 0.0;
  for (std::size_t k = 0; k < m.size(); ++k) sum += (m[k] - c.mass_loss[k]) * (m[k] - c.mass_loss[k]);
  return std::sqrt(sum / static_cast<double>(m.size()));
}

std::string utc_now() {
  const std::time_t now = std::time(nullptr);
  char text[32];
  std::strftime(text, sizeof text, "%Y-%m-%dT%H:%M:%SZ", std::gmtime(&now));
  return text;
}

void write_params(const TrainFitOptions& o, const ThesisErosionParams& p, const std::vector<training::FittedParameter>& fitted,
                  const std::string& fitted_to, const std::string& metrics) {
  const std::string name = std::filesystem::path(o.out).stem().string();
  char line[256];
  std::string text = "# Erosion law fitted by `suffusion train fit` (" + o.method + ", " + utc_now() + ", " +
                     SUFFUSION_GIT_DESCRIBE + ").\n# Standard errors:";
  for (const training::FittedParameter& f : fitted) {
    std::snprintf(line, sizeof line, " %s %.3g %s;", training::parameter_name(f.parameter), f.standard_error,
                  training::parameter_unit(f.parameter));
    text += line;
  }
  text += "\nkind = \"element_params\"\nname = \"" + name + "\"\ndescription = \"Erosion law fitted to dem_ref suffusion runs\"\n\n";
  text += "[provenance]\nsource = \"suffusion train fit, " + o.method + " (thesis §6.2.3), " + SUFFUSION_GIT_DESCRIBE + "\"\n";
  char peak[32];
  std::snprintf(peak, sizeof peak, "%g", o.peak_stress_ratio);
  text += "fitted_to = \"" + fitted_to + "\"\nnotes = \"" + metrics + "; use with M_p = " + peak + "\"\n\n[units]\ntime = \"s\"\nvelocity = \"m/s\"\nmass_loss = \"fraction\"\n\n[erosion]\n";
  char block[1024];
  std::snprintf(block, sizeof block,
                "lambda_e = %.17g\na_e = %.17g\nb_e = %.17g\np_ref = %.17g  # kPa\nm_0 = %.17g\nL_1 = %.17g\nL_2 = %.17g\n"
                "c_e = %.17g\nonset_steepness = %.17g  # s/m\nv_fc = %.17g  # m/s\n",
                p.rate_coefficient, p.velocity_exponent, p.stress_exponent, p.reference_stress_Pa / 1e3, p.max_final_loss,
                p.stress_coefficient, p.stress_ratio_coefficient, p.stress_ratio_exponent, p.onset_steepness_s_m,
                p.critical_velocity_m_s);
  text += block;
  replace_atomically(o.out, [&](const std::filesystem::path& temporary) {
    std::ofstream out(temporary);
    out << text;
    if (!out.flush()) throw std::runtime_error("train fit: cannot write " + temporary.string());
  });
}

int train_fit(const TrainFitOptions& o) {
  if (o.method != "staged" && o.method != "joint") throw BadInput("train fit: --method must be staged or joint");
  if (o.out.size() < 5 || o.out.compare(o.out.size() - 5, 5, ".toml") != 0) throw BadInput("train fit: --out must end in .toml");
  std::vector<training::ErosionCase> fit_cases, held_cases;
  const std::set<std::string> held(o.hold_out.begin(), o.hold_out.end());
  std::string fitted_to;
  for (const std::string& file : o.runs) {
    training::ErosionCase c;
    try {
      c = training::erosion_case_from_run(file, o.peak_stress_ratio);
    } catch (const std::invalid_argument& error) {
      throw BadInput(error.what());
    }
    char entry[300];
    std::snprintf(entry, sizeof entry, "%s%s (%016llx)", fitted_to.empty() ? "" : ", ",
                  std::filesystem::path(file).filename().string().c_str(),
                  static_cast<unsigned long long>(file_checksum(file)));
    (held.count(c.name) != 0 ? held_cases : fit_cases).push_back(c);
    if (held.count(c.name) == 0) fitted_to += entry;
  }
  if (held_cases.size() != held.size()) throw BadInput("train fit: a --hold-out scene names none of the run files");
  training::LeastSquaresSettings settings;
  settings.seed = o.seed;
  const auto start = std::chrono::steady_clock::now();
  ThesisErosionParams params = thesis_table_6_3_cfd_dem();  // the start; p_ref held at 50 kPa
  std::vector<training::FittedParameter> fitted;
  double rms = 0.0;
  try {
    if (o.method == "staged") {
      const training::ErosionFit finals = training::fit_erosion_law(fit_cases, training::ErosionFitTarget::final_losses, params, settings);
      const training::ErosionFit curves = training::fit_erosion_law(fit_cases, training::ErosionFitTarget::time_curves, finals.params, settings);
      params = curves.params;
      fitted = finals.fitted;
      fitted.insert(fitted.end(), curves.fitted.begin(), curves.fitted.end());
      rms = curves.rms_residual;
    } else {
      const training::ErosionFit joint = training::fit_erosion_law(fit_cases, training::ErosionFitTarget::joint, params, settings);
      params = joint.params;
      fitted = joint.fitted;
      rms = joint.rms_residual;
    }
  } catch (const std::invalid_argument& error) {
    throw BadInput(error.what());
  }
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  bool usable = true;
  for (const training::FittedParameter& f : fitted) {
    std::printf("%-9s %12.5g +- %-10.3g %-16s bounds [%g, %g]%s\n", training::parameter_name(f.parameter), f.value,
                f.standard_error, training::parameter_unit(f.parameter), f.lower, f.upper, f.at_bound ? "  AT ITS BOUND" : "");
    usable = usable && !f.at_bound && std::isfinite(f.standard_error);
  }
  char metrics[200];
  std::snprintf(metrics, sizeof metrics, "%zu runs fitted, rms error of the mass-loss curves %.4f", fit_cases.size(), rms);
  std::printf("%s (fit %.2f s)\n", metrics, seconds);
  for (const training::ErosionCase& c : fit_cases) std::printf("  fitted   %-18s rms %.4f\n", c.name.c_str(), rms_error(c, params));
  for (const training::ErosionCase& c : held_cases) std::printf("  held out %-18s rms %.4f\n", c.name.c_str(), rms_error(c, params));
  if (!usable && !o.accept_bounds) {
    std::cerr << "suffusion: train fit: a parameter lies at its bound or has no finite standard error: the data do not "
                 "determine it; nothing written (--accept-bounds writes it anyway, marked)\n";
    return exit_run_failed;
  }
  std::string notes = metrics;
  for (const training::FittedParameter& f : fitted) {
    if (f.at_bound) notes += std::string("; ") + training::parameter_name(f.parameter) + " at its bound, not determined by the data";
  }
  write_params(o, params, fitted, fitted_to, notes);
  std::cout << "wrote " << o.out << '\n';
  return exit_ok;
}

}  // namespace

void add_train(CLI::App& app, int& exit_code) {
  auto* train = app.add_subcommand("train", "calibrate the predictor's laws to reference runs");
  train->require_subcommand(1);
  auto* fit = train->add_subcommand("fit", "fit the erosion law (thesis Eqs 6.1-6.2) to constant-gradient suffusion runs");
  auto o = std::make_shared<TrainFitOptions>();
  fit->add_option("runs", o->runs, "dem_ref suffusion run files (.h5)")->required()->check(CLI::ExistingFile);
  fit->add_option("-o,--out", o->out, "parameter file to write (.toml)")->required();
  fit->add_option("--hold-out", o->hold_out, "scenes left out of the fit and scored after it")->delimiter(',');
  fit->add_option("--method", o->method, "staged (Eq 6.2 to final losses, then Eq 6.1; the thesis') or joint");
  fit->add_option("--peak-stress-ratio", o->peak_stress_ratio, "M_p of Eq 6.2 (default 0.85, HK-CDG)")
      ->check(CLI::Range(0.01, 10.0));
  fit->add_option("--seed", o->seed, "of the global search (default 1)");
  fit->add_flag("--accept-bounds", o->accept_bounds,
                "write the parameter file even when a parameter ends at its bound (noted in the file)");
  fit->footer("Example: suffusion train fit runs/table6-2/*.h5 --hold-out hk-table6-2-02,hk-table6-2-06,hk-table6-2-09 "
              "-o configs/params/hk_cdg_dem_fidelity1.toml");
  train->footer("Example: suffusion train sweep configs/sweeps/table6-2-fidelity1.toml\n"
                "         suffusion train fit runs/sweeps/table6-2-fidelity1/*.h5 -o fitted.toml");
  fit->callback([o, &exit_code] { exit_code = train_fit(*o); });
  add_train_sweep(*train, exit_code);
}

}  // namespace suffusion::cli
