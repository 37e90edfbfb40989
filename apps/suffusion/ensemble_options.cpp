#include "ensemble_options.hpp"

#include <cstdint>

namespace suffusion::cli {

void add_ensemble_options(CLI::App& command, training::EnsembleOptions& options, const std::string& run_dir) {
  command.add_option("--seeds", options.seeds, "runs per scene, seeds 1..N (default 3)")->check(CLI::Range(1, 100));
  command.add_option("--fidelity", options.fidelity, "run the scenes with F times their coarse grains (default 1)")
      ->check(CLI::Range(std::int64_t{1}, std::int64_t{1000}));
  command.add_option("--processes", options.processes, "runs at a time, one core each (default 1)")
      ->check(CLI::Range(std::int64_t{1}, std::int64_t{256}));
  command.add_option("--out-dir", options.out_dir,
                     "where the table and CSV go (default: docs/figures; the run files go to " + run_dir + ")");
  add_resume_flag(command, options.resume);
}

void add_resume_flag(CLI::App& command, bool& resume) {
  command.add_flag("--resume", resume,
                   "keep the run files this build made before from the same scene (same git describe and scene "
                   "text): complete ones as they are, partial ones resumed from their checkpoints; default: every "
                   "run afresh");
}

}  // namespace suffusion::cli
