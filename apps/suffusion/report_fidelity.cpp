// `suffusion report fidelity SCENE [--fidelities A,B] [--seeds N] [--tolerance T] [--processes P] [--resume]`:
// does the scene's final mass loss hold when it runs larger? Runs SCENE at two fidelities (A and B times
// its coarse grains), N seeds each, and compares the mean final mass loss: exit 0 when the
// change is within T (absolute, mass-loss ratio), 1 when it is not. A long check, not a test:
// the fidelities at which the mass loss settles take minutes per run (docs/cfd.md).
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iostream>

#include "commands.hpp"
#include "rve_runs.hpp"

namespace suffusion::cli {

namespace {

struct FidelityOptions {
  std::string scene_file;
  std::vector<std::int64_t> fidelities{2, 4};
  int seeds = 2;
  double tolerance = 0.02;
  std::int64_t processes = 1;
  bool resume = false;
};

int report_fidelity(const FidelityOptions& o) {
  if (!std::filesystem::exists(o.scene_file)) throw BadInput("report fidelity: no scene file " + o.scene_file);
  const std::string runs = "runs/fidelity";
  std::filesystem::create_directories(runs);
  std::vector<Spread> loss;
  char line[256];
  for (const std::int64_t fidelity : o.fidelities) {
    std::vector<RveRun> list;
    for (int seed = 1; seed <= o.seeds; ++seed) list.push_back({o.scene_file, seed, std::nullopt});
    std::vector<double> values;
    double grains = 0.0;
    const std::string name = "fidelity" + std::to_string(fidelity);
    for (const RveOutcome& r : run_rves(list, fidelity, runs, o.processes, name, o.resume)) {
      values.push_back(r.mass_loss);
      grains = r.grains;
      std::cerr << "report fidelity: " << r.scene << " fidelity " << fidelity << " seed " << r.seed << ": mass loss "
                << r.mass_loss << " (" << r.grains << " grains, " << r.wall_s << " s)\n";
    }
    loss.push_back(spread(values));
    std::snprintf(line, sizeof line, "fidelity %lld (%.0f grains): final mass loss %.2f %% (%.2f-%.2f, +- %.2f)\n",
                  static_cast<long long>(fidelity), grains, 100 * loss.back().mean, 100 * loss.back().low,
                  100 * loss.back().high, 100 * loss.back().standard_error);
    std::cout << line;
  }
  const double change = loss[1].mean - loss[0].mean;
  const bool within = std::fabs(change) <= o.tolerance;
  std::snprintf(line, sizeof line, "change %+.2f %% against a tolerance of %.2f %%: %s\n", 100 * change, 100 * o.tolerance,
                within ? "within" : "BEYOND");
  std::cout << line;
  return within ? exit_ok : exit_run_failed;
}

}  // namespace

void add_report_fidelity(CLI::App& report, int& exit_code) {
  auto* command = report.add_subcommand(
      "fidelity", "does a scene's final mass loss hold at a higher fidelity? (exit 1 when it changes beyond the tolerance)");
  auto options = std::make_shared<FidelityOptions>();
  command->add_option("scene", options->scene_file, "a dem scene with a suffusion test")->required();
  command->add_option("--fidelities", options->fidelities, "the two fidelities (default 2,4)")
      ->delimiter(',')
      ->expected(2)
      ->check(CLI::Range(std::int64_t{1}, std::int64_t{1000}));
  command->add_option("--seeds", options->seeds, "runs per fidelity, seeds 1..N (default 2)")->check(CLI::Range(1, 100));
  command->add_option("--tolerance", options->tolerance, "accepted change of the mean final mass loss (default 0.02)")
      ->check(CLI::Range(0.0, 1.0));
  command->add_option("--processes", options->processes, "runs at a time, one core each (default 1)")
      ->check(CLI::Range(std::int64_t{1}, std::int64_t{256}));
  add_resume_flag(*command, options->resume);
  command->footer(
      "Example: suffusion report fidelity configs/scenes/rve/t1-d0-cp50.toml --fidelities 4,8 --seeds 2 --processes 2");
  command->callback([options, &exit_code] { exit_code = report_fidelity(*options); });
}

}  // namespace suffusion::cli
