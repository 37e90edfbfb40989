#include "suffusion/training/rve_runs.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <map>
#include <stdexcept>

#include "suffusion/common/format.hpp"
#include "suffusion/common/run_file.hpp"
#include "suffusion/git_describe.hpp"
#include "suffusion/training/scene_files.hpp"
#include "suffusion/training/sweep_cases.hpp"

namespace suffusion::training {

namespace {

std::string rve_run_file(const std::string& run_dir, const std::string& name, std::int64_t fidelity, const RveRun& r) {
  std::string window;
  if (r.settling_window_s) window = "-settling" + format_number(*r.settling_window_s) + "s";
  return run_dir + "/" + name + "-fidelity" + std::to_string(fidelity) + "-seed" + std::to_string(r.seed) + window + ".h5";
}

// Whether the run file was made by this build (the same git describe) from this scene text.
bool made_by_this_build(const std::filesystem::path& run_file, const std::string& scene_toml) {
  if (!std::filesystem::exists(run_file)) return false;
  try {
    const RunReader run(run_file);
    return run.text_attribute("git_describe") == SUFFUSION_GIT_DESCRIBE && run.text_attribute("scene_toml") == scene_toml;
  } catch (const std::exception&) {
    return false;  // damaged: run afresh
  }
}

RveOutcome outcome_of(const std::string& run_file, const std::string& scene, std::int64_t seed) {
  const RunReader run(run_file);
  RveOutcome o{scene, seed};
  o.wall_s = run.real_attribute("wall_seconds");
  std::map<std::string, double> s;
  for (const SummaryValue& v : run.summary()) s[v.name] = v.value;
  o.settling_window_s = s.at("settling_window");
  o.grains = s.at("prepared_grains");
  o.void_ratio = s.at("prepared_void_ratio");
  o.mass_loss = s.at("final_mass_loss_ratio");
  o.critical = s.at("critical_gradient");
  o.lambda = s.at("erosion_constant");
  o.erosion_wall_per_simulated = s.at("erosion_wall_time_per_simulated_time");
  return o;
}

}  // namespace

std::vector<RveOutcome> run_rves(const std::vector<RveRun>& runs, std::int64_t fidelity, const std::string& run_dir,
                                 std::int64_t processes, const std::string& name, bool resume,
                                 std::ostream& progress) {
  const SweepFile pool{name, "", 0, fidelity, run_dir, processes};
  std::vector<SweepCase> cases;
  std::vector<std::string> names;  // of the scenes, as the outcomes carry them
  for (const RveRun& r : runs) {
    const DemScene scene = load_dem_scene(r.scene_file);
    names.push_back(scene.name);
    SweepCase c;
    c.scene_file = r.scene_file;
    c.seed = r.seed;
    c.run_file = rve_run_file(run_dir, names.back(), fidelity, r);
    if (r.settling_window_s) c.dem_arguments = {"--settling-window", format_number(*r.settling_window_s)};
    if (resume && made_by_this_build(c.run_file, scene.scene_toml)) {
      keep_if_complete(c);  // or else launch() resumes it from its checkpoint
    } else {
      std::filesystem::remove(c.run_file);  // afresh: no result of another build is kept
    }
    cases.push_back(c);
  }
  if (run_in_pool(pool, cases, processes, progress) > 0) {
    throw std::runtime_error(name + ": " + std::to_string(count(cases, "failed")) + " of " +
                             std::to_string(cases.size()) + " runs failed (their logs beside the run files in " +
                             run_dir + ")");
  }
  std::vector<RveOutcome> outcomes;
  for (std::size_t k = 0; k < cases.size(); ++k) {
    outcomes.push_back(outcome_of(cases[k].run_file.string(), names[k], cases[k].seed));
  }
  return outcomes;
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

}  // namespace suffusion::training
