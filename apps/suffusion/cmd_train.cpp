// `suffusion train`: the offline calibration of the predictor's laws to reference runs. Its
// subcommands live in train_*.cpp.
#include "commands.hpp"

namespace suffusion::cli {

void add_train(CLI::App& app, int& exit_code) {
  auto* train = app.add_subcommand("train", "calibrate the predictor's laws to reference runs");
  train->require_subcommand(1);
  train->footer("Example: suffusion train sweep configs/sweeps/table6-2-fidelity1.toml\n"
                "         suffusion train fit runs/sweeps/table6-2-fidelity1/table6-2-fidelity1.csv -o fitted.toml");
  add_train_sweep(*train, exit_code);
  add_train_fit(*train, exit_code);
  add_train_fit_dam(*train, exit_code);
  add_train_report(*train, exit_code);
}

}  // namespace suffusion::cli
