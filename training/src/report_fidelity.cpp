#include "suffusion/training/report_fidelity.hpp"

#include <cmath>
#include <filesystem>
#include <ostream>

#include "print_to.hpp"
#include "suffusion/common/bad_input.hpp"
#include "suffusion/training/rve_runs.hpp"

namespace suffusion::training {

bool report_fidelity(const FidelityOptions& o, std::ostream& out, std::ostream& progress) {
  if (!std::filesystem::exists(o.scene_file)) throw BadInput("report fidelity: no scene file " + o.scene_file);
  const std::string runs = "runs/fidelity";
  std::filesystem::create_directories(runs);
  std::vector<Spread> loss;
  for (const std::int64_t fidelity : o.fidelities) {
    std::vector<RveRun> list;
    for (int seed = 1; seed <= o.seeds; ++seed) list.push_back({o.scene_file, seed, std::nullopt});
    std::vector<double> values;
    double grains = 0.0;
    const std::string name = "fidelity" + std::to_string(fidelity);
    for (const RveOutcome& r : run_rves(list, fidelity, runs, o.processes, name, o.resume, progress)) {
      values.push_back(r.mass_loss);
      grains = r.grains;
      progress << "report fidelity: " << r.scene << " fidelity " << fidelity << " seed " << r.seed << ": mass loss "
               << r.mass_loss << " (" << r.grains << " grains, " << r.wall_s << " s)\n";
    }
    loss.push_back(spread(values));
    print_to(out, "fidelity %lld (%.0f grains): final mass loss %.2f %% (%.2f-%.2f, +- %.2f)\n",
             static_cast<long long>(fidelity), grains, 100 * loss.back().mean, 100 * loss.back().low,
             100 * loss.back().high, 100 * loss.back().standard_error);
  }
  const double change = loss[1].mean - loss[0].mean;
  const bool within = std::fabs(change) <= o.tolerance;
  print_to(out, "change %+.2f %% against a tolerance of %.2f %%: %s\n", 100 * change, 100 * o.tolerance,
           within ? "within" : "BEYOND");
  return within;
}

}  // namespace suffusion::training
