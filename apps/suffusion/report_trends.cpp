// `suffusion report trends [--trend KEY]... [--check] [--seeds N] [--starts K] [--fidelity F] [--processes P]
// [--out-dir DIR] [--resume]`: the options of the trends report in training/ (report_trends.hpp).
// Exit 1 with --check unless every trend reported holds.
#include <iostream>
#include <memory>

#include "commands.hpp"
#include "ensemble_options.hpp"
#include "suffusion/training/report_trends.hpp"

namespace suffusion::cli {

void add_report_trends(CLI::App& report, int& exit_code) {
  auto* command = report.add_subcommand(
      "trends", "the trends of thesis §6.2.2 and §3.3.3 (gradient, mean stress, anisotropy) on the scaled scenes");
  auto options = std::make_shared<training::TrendsOptions>();
  add_ensemble_options(*command, options->ensemble, "runs/trends");
  command->add_option("--trend", options->keys,
                      "report only these trends (repeatable; default all), running only their scenes; the files "
                      "are named by them (trends-KEY.md)")
      ->check(CLI::IsMember(training::trend_keys()));
  command->add_option("--starts", options->starts,
                      "runs of each seed's sample, its gravity balance ended at K settling windows around the "
                      "scene's (0.8, 1, 1.2 times for K = 3; default 1: the scene's own)")
      ->check(CLI::Range(1, 9));
  command->add_flag("--check", options->check, "exit 1 unless every trend reported holds");
  command->footer("Example: suffusion report trends --seeds 3\n"
                  "         suffusion report trends --seeds 2 --fidelity 4 --processes 2   (writes trends-fidelity4.md)\n"
                  "         suffusion report trends --trend critical-gradient --seeds 2 --fidelity 4 --check\n"
                  "         suffusion report trends --trend t4 --seeds 3 --starts 3 --fidelity 4 --processes 2");
  command->callback([options, &exit_code] {
    exit_code = training::report_trends(*options, std::cout, std::cerr) ? exit_ok : exit_run_failed;
  });
}

}  // namespace suffusion::cli
