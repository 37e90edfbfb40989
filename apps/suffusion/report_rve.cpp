// `suffusion report rve [--seeds N] [--fidelity F] [--processes P] [--out-dir DIR] [--resume]`:
// the options of the Table 3.1 report in training/ (report_rve.hpp).
#include <iostream>
#include <memory>

#include "commands.hpp"
#include "ensemble_options.hpp"
#include "suffusion/training/report_rve.hpp"

namespace suffusion::cli {

void add_report_rve(CLI::App& report, int& exit_code) {
  auto* rve = report.add_subcommand(
      "rve", "the scaled suffusion scenes of thesis Table 3.1 (configs/scenes/rve/t*.toml) against the thesis");
  auto options = std::make_shared<training::EnsembleOptions>();
  add_ensemble_options(*rve, *options, "runs/rve");
  rve->footer("Example: suffusion report rve --seeds 3\n"
              "         suffusion report rve --seeds 2 --fidelity 4 --processes 2   (writes rve-table3-1-fidelity4.md)");
  rve->callback([options, &exit_code] {
    training::report_rve(*options, std::cout, std::cerr);
    exit_code = exit_ok;
  });
}

}  // namespace suffusion::cli
