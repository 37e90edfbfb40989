// Runs of the scaled suffusion scenes for the reports (`report rve`, `report trends`, `report
// fidelity`): runs of scenes at seeds and a fidelity, their summary values, statistics over seeds.
#pragma once

#include <cstdint>
#include <iosfwd>
#include <optional>
#include <string>
#include <vector>

namespace suffusion::training {

struct RveOutcome {
  std::string scene;
  std::int64_t seed = 0;
  double settling_window_s = 0.0;  // of the run's gravity balance
  double grains = 0.0, void_ratio = 0.0, mass_loss = 0.0, critical = 0.0, lambda = 0.0, wall_s = 0.0;
  double erosion_wall_per_simulated = 0.0;  // s/s
};

// Runs every (scene file, seed) at `fidelity` as `suffusion dem` processes, `processes` at a time,
// with the pool's progress on `progress` and its catalogue (run_dir/NAME.csv; sweep_cases.hpp),
// run files named by scene, fidelity, seed and, where a run overrides it, the settling window; the
// outcomes in the order given. Every run starts afresh unless `resume`: then a run file that this
// build made (the same git describe) from the same scene text is kept when complete and resumed
// from its checkpoint when partial, so that a report killed part way loses only what its runs in
// progress did since their last checkpoint. Throws std::runtime_error when a run fails.
struct RveRun {
  std::string scene_file;
  std::int64_t seed = 1;
  std::optional<double> settling_window_s;  // none: the scene's
};
std::vector<RveOutcome> run_rves(const std::vector<RveRun>& runs, std::int64_t fidelity, const std::string& run_dir,
                                 std::int64_t processes, const std::string& name, bool resume,
                                 std::ostream& progress);

// Mean, range and standard error of the mean (0 for one value) of `values`.
struct Spread {
  double mean = 0.0, low = 0.0, high = 0.0, standard_error = 0.0;
};
Spread spread(const std::vector<double>& values);

// The options of an ensemble report: seeds 1..N, the fidelity, where the tables go.
struct EnsembleOptions {
  int seeds = 3;
  std::int64_t fidelity = 1;
  std::int64_t processes = 1;
  std::string out_dir = "docs/figures";
  bool resume = false;  // keep what this build ran before (run_rves)
};

}  // namespace suffusion::training
