// `suffusion train fit-dam SWEEP.toml [--fine SWEEP.toml] [--cells N] -o PARAMS.toml --report DIR`:
// the dam model fitted to a dam sweep and measured on its held-out runs (training/dam_report.hpp).
#include <iostream>
#include <memory>

#include "commands.hpp"
#include "suffusion/training/dam_report.hpp"

namespace suffusion::cli {

void add_train_fit_dam(CLI::App& train, int& exit_code) {
  auto* fit = train.add_subcommand("fit-dam", "fit the dam model to a fem_ref dam sweep and measure it on its held-out runs");
  auto o = std::make_shared<training::DamFitOptions>();
  fit->add_option("sweep", o->sweep_file, "the dam sweep (kind = \"sweep\"; its runs and their twins NAME-off)")
      ->required()
      ->check(CLI::ExistingFile);
  fit->add_option("--fine", o->fine_sweep_file, "a sweep of fine-mesh twins (fine-NAME) drawn with the held-out runs")
      ->check(CLI::ExistingFile);
  fit->add_option("--cells", o->written_cells, "cells of the fit written (default 8; one of 1, 2, 4, 8, 16)");
  fit->add_option("-o,--out", o->out, "dam parameter file to write (.toml)")->required();
  fit->add_option("--report", o->report_dir, "folder of the figures and charts")->required();
  fit->footer("Example: suffusion train fit-dam configs/sweeps/dam-coarse.toml --fine configs/sweeps/dam-fine.toml \\\n"
              "           -o configs/params/dam-coarse.toml --report runs/reports/dam");
  fit->callback([o, &exit_code] { exit_code = training::fit_and_report_dam(*o, std::cout); });
}

}  // namespace suffusion::cli
