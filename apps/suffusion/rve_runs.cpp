#include "rve_runs.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <map>
#include <ostream>

#include "dem_run.hpp"
#include "suffusion/common/run_file.hpp"

namespace suffusion::cli {

RveOutcome run_rve(const std::string& file, std::int64_t seed, std::int64_t fidelity, const std::string& run_dir) {
  DemScene scene = at_fidelity(load_dem_scene(file), fidelity);
  scene.seed = seed;
  DemRunOptions options;
  options.run_file =
      run_dir + "/" + scene.name + "-fidelity" + std::to_string(fidelity) + "-seed" + std::to_string(seed) + ".h5";
  options.progress = ProgressStyle::quiet;
  const auto start = std::chrono::steady_clock::now();
  std::ostream quiet(nullptr);
  run_dem_scene(scene, options, quiet);
  RveOutcome o{scene.name, seed};
  o.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  std::map<std::string, double> s;
  for (const SummaryValue& v : RunReader(options.run_file).summary()) s[v.name] = v.value;
  o.grains = s.at("prepared_grains");
  o.void_ratio = s.at("prepared_void_ratio");
  o.mass_loss = s.at("final_mass_loss_ratio");
  o.critical = s.at("critical_gradient");
  o.lambda = s.at("erosion_constant");
  o.erosion_wall_per_simulated = s.at("erosion_wall_time_per_simulated_time");
  return o;
}

Spread spread(const std::vector<double>& values) {
  Spread s;
  if (values.empty()) return s;
  const double n = static_cast<double>(values.size());
  s.low = *std::min_element(values.begin(), values.end());
  s.high = *std::max_element(values.begin(), values.end());
  for (const double v : values) s.mean += v / n;
  if (values.size() > 1) {
    double squares = 0.0;
    for (const double v : values) squares += (v - s.mean) * (v - s.mean);
    s.standard_error = std::sqrt(squares / (n - 1.0) / n);
  }
  return s;
}

void add_ensemble_options(CLI::App& command, EnsembleOptions& options, const std::string& run_dir) {
  command.add_option("--seeds", options.seeds, "runs per scene, seeds 1..N (default 3)")->check(CLI::Range(1, 100));
  command.add_option("--fidelity", options.fidelity, "run the scenes with F times their coarse grains (default 1)")
      ->check(CLI::Range(std::int64_t{1}, std::int64_t{1000}));
  command.add_option("--out-dir", options.out_dir,
                     "where the table and CSV go (default: docs/figures; the run files go to " + run_dir + ")");
}

}  // namespace suffusion::cli
