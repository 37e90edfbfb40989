// `suffusion train report PARAMS.toml CATALOGUE.csv... [--compare CATALOGUE.csv...] [--out-dir DIR]`:
// the options of the validation report in training/ (train_report.hpp).
#include <iostream>
#include <memory>

#include "commands.hpp"
#include "suffusion/training/scene_files.hpp"
#include "suffusion/training/train_report.hpp"

namespace suffusion::cli {

void add_train_report(CLI::App& train, int& exit_code) {
  auto* report = train.add_subcommand("report", "validation report of a fitted erosion law, with the speed-versus-accuracy chart");
  auto o = std::make_shared<training::TrainReportOptions>();
  report->add_option("params", o->params_file, "parameter file written by `train fit`")->required()->check(CLI::ExistingFile);
  report->add_option("runs", o->inputs, "the sweep catalogues (.csv) or run files it was fitted to and held out")
      ->required()
      ->check(CLI::ExistingFile);
  report->add_option("--compare", o->compare, "catalogues of the same scenes at other fidelities (chart levels)")
      ->check(CLI::ExistingFile);
  report->add_option("--out-dir", o->out_dir, "where report.md, the PNGs and CSVs go (default docs/figures/train)");
  report->footer("Example: suffusion train report configs/params/hk_cdg_dem_fidelity4.toml "
                 "runs/sweeps/table6-2-fidelity4/table6-2-fidelity4.csv --compare "
                 "runs/sweeps/table6-2-fidelity1/table6-2-fidelity1.csv --out-dir docs/figures/train-hk_cdg_dem_fidelity4");
  report->callback([o, &exit_code] {
    training::write_train_report(*o, training::load_kind(o->params_file, "element_params"), std::cout, std::cerr);
    exit_code = exit_ok;
  });
}

}  // namespace suffusion::cli
