// `suffusion train sweep SWEEP.toml [--processes N]`: the options of the sweep in training/
// (train_sweep.hpp). Exit 0 when every case is complete, 1 otherwise.
#include <iostream>
#include <memory>

#include "commands.hpp"
#include "suffusion/training/scene_files.hpp"
#include "suffusion/training/train_sweep.hpp"

namespace suffusion::cli {

namespace {

int train_sweep(const std::string& file, std::int64_t processes_option) {
  const SweepFile sweep = make_sweep(training::load_kind(file, "sweep"));
  const training::SweepOutcome outcome = training::run_sweep(sweep, processes_option, std::cerr);
  const int result = outcome.complete ? exit_ok : exit_run_failed;
  if (!outcome.speaks_for_sweep) return result;
  std::cout << "catalogue    " << training::catalogue_path(sweep).string() << " ("
            << training::count(outcome.cases, "complete") << " complete, " << training::count(outcome.cases, "failed")
            << " failed)\n";
  return result;
}

}  // namespace

void add_train_sweep(CLI::App& train, int& exit_code) {
  auto* sweep = train.add_subcommand("sweep", "run a sweep's reference runs as parallel processes, resuming interrupted ones");
  auto file = std::make_shared<std::string>();
  auto processes = std::make_shared<std::int64_t>(0);
  sweep->add_option("sweep", *file, "sweep file (TOML, kind = \"sweep\")")->required();
  sweep->add_option("--processes", *processes, "runs at a time (overrides the file's processes; not under mpirun)")
      ->check(CLI::Range(std::int64_t{1}, std::int64_t{256}));
  sweep->footer("Example: suffusion train sweep configs/sweeps/table6-2-fidelity4.toml --processes 2\n"
                "         mpirun -np 8 suffusion train sweep configs/sweeps/table6-2-fidelity4.toml");
  sweep->callback([file, processes, &exit_code] { exit_code = train_sweep(*file, *processes); });
}

}  // namespace suffusion::cli
