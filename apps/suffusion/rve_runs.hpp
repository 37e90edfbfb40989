// Runs of the scaled suffusion scenes for the reports (`report rve`, `report trends`): one run
// of a scene at a seed and fidelity, its summary values, and statistics over seeds.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

namespace suffusion::cli {

struct RveOutcome {
  std::string scene;
  std::int64_t seed = 0;
  double grains = 0.0, void_ratio = 0.0, mass_loss = 0.0, critical = 0.0, lambda = 0.0, wall_s = 0.0;
  double erosion_wall_per_simulated = 0.0;  // s/s
};

// Runs `file` quietly, its run file in `run_dir` (named by scene, fidelity and seed).
RveOutcome run_rve(const std::string& file, std::int64_t seed, std::int64_t fidelity, const std::string& run_dir);

// Mean, range and standard error of the mean (0 for one value) of `values`.
struct Spread {
  double mean = 0.0, low = 0.0, high = 0.0, standard_error = 0.0;
};
Spread spread(const std::vector<double>& values);

// The options of an ensemble report: seeds 1..N, the fidelity, where the tables go.
struct EnsembleOptions {
  int seeds = 3;
  std::int64_t fidelity = 1;
  std::string out_dir = "docs/figures";
};
void add_ensemble_options(CLI::App& command, EnsembleOptions& options, const std::string& run_dir);

}  // namespace suffusion::cli
