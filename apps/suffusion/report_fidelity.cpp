// `suffusion report fidelity SCENE [--fidelities A,B] [--seeds N] [--tolerance T] [--processes P] [--resume]`:
// the options of the fidelity check in training/ (report_fidelity.hpp). Exit 0 when the change of
// the mean final mass loss is within T, 1 when it is not.
#include <iostream>
#include <memory>

#include "commands.hpp"
#include "ensemble_options.hpp"
#include "suffusion/training/report_fidelity.hpp"

namespace suffusion::cli {

void add_report_fidelity(CLI::App& report, int& exit_code) {
  auto* command = report.add_subcommand(
      "fidelity", "does a scene's final mass loss hold at a higher fidelity? (exit 1 when it changes beyond the tolerance)");
  auto options = std::make_shared<training::FidelityOptions>();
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
  command->callback([options, &exit_code] {
    exit_code = training::report_fidelity(*options, std::cout, std::cerr) ? exit_ok : exit_run_failed;
  });
}

}  // namespace suffusion::cli
