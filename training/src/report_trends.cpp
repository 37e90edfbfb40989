#include "suffusion/training/report_trends.hpp"

#include <cmath>
#include <filesystem>
#include <fstream>
#include <ostream>
#include <set>

#include "print_to.hpp"
#include "suffusion/common/bad_input.hpp"
#include "suffusion/common/format.hpp"
#include "suffusion/training/rve_runs.hpp"
#include "suffusion/training/scene_files.hpp"
#include "trend_design.hpp"

namespace suffusion::training {

using namespace trend_design;

namespace {

constexpr const char* scene_dir = "configs/scenes/rve/";
constexpr double start_step = 0.2;  // between the settling windows of two starts, relative to the scene's

}  // namespace

bool report_trends(const TrendsOptions& options, std::ostream& out, std::ostream& progress) {
  const int seeds = options.ensemble.seeds, starts = options.starts;
  const std::int64_t fidelity = options.ensemble.fidelity;
  const std::string& out_dir = options.ensemble.out_dir;
  const std::vector<const Trend*> chosen = selected_trends(options.keys);
  const std::string runs = "runs/trends";
  std::filesystem::create_directories(runs);
  std::vector<RveRun> list;
  std::vector<const Scene*> used;
  std::set<double> scene_windows_s;  // the scenes' own settling windows, for the table's header
  for (const Scene& scene : scenes()) {
    if (!needed(chosen, scene.file)) continue;
    used.push_back(&scene);
    const std::string file = std::string(scene_dir) + scene.file + ".toml";
    if (!std::filesystem::exists(file)) throw BadInput("report trends: no scene " + file + " (run from the repository root)");
    const double window_s = load_dem_scene(file).settling_window_s;
    if (starts > 1 && window_s == 0.0) {
      throw BadInput("report trends --starts " + std::to_string(starts) + ": " + file +
                     " judges no settling (preparation.settling_window = 0), and the starts are settling windows "
                     "around the scene's; accepted: --starts 1 for it");
    }
    scene_windows_s.insert(window_s);
    for (int seed = 1; seed <= seeds; ++seed) {
      for (int k = 0; k < starts; ++k) {
        RveRun run{file, seed, std::nullopt};
        // to the microsecond, so that the run files are named by round numbers
        if (starts > 1) run.settling_window_s = std::round(1e6 * window_s * (1.0 + start_step * (k - 0.5 * (starts - 1)))) / 1e6;
        list.push_back(run);
      }
    }
  }
  // run_rves keeps the order given: `seeds` x `starts` outcomes per scene used, start innermost.
  const std::vector<RveOutcome> ran =
      run_rves(list, fidelity, runs, options.ensemble.processes, "trends-fidelity" + std::to_string(fidelity),
               options.ensemble.resume, progress);
  Outcomes outcomes;
  for (std::size_t k = 0; k < ran.size(); ++k) {
    Runs& scene = outcomes[used[k / (seeds * starts)]->file];
    if (k % starts == 0) scene.emplace_back();
    scene.back().push_back(ran[k]);
  }
  std::filesystem::create_directories(out_dir);
  // A report of some trends is named by them, so that it never overwrites the full report.
  std::string base = out_dir + "/trends" + (fidelity == 1 ? "" : "-fidelity" + std::to_string(fidelity));
  for (const std::string& key : options.keys) base += "-" + key;
  if (starts > 1) base += "-starts" + std::to_string(starts);
  std::ofstream csv(base + ".csv");
  csv << "scene,seed,settling_window_s,grains,prepared_void_ratio,final_mass_loss_ratio,critical_gradient,wall_s\n";
  csv.precision(17);
  std::ofstream md(base + ".md");
  md << "Fidelity " << fidelity << ", seeds 1-" << seeds;
  if (starts > 1) {
    const double low = 1.0 - start_step * 0.5 * (starts - 1), high = 1.0 + start_step * 0.5 * (starts - 1);
    md << ", each from " << starts << " starts (settling windows " << format_number(low) << "-"
       << format_number(high) << " times the scene's";
    if (scene_windows_s.size() == 1) {
      md << ": " << format_number(list.front().settling_window_s.value()) << "-"
         << format_number(list[starts - 1].settling_window_s.value()) << " s";
    }
    md << ")";
  }
  md << ".\n\n"
     << "| scene | design | grains | e prepared | final mass loss, mean (range) | critical gradient, mean (range) |\n"
     << "|---|---|---|---|---|---|\n";
  for (const Scene* scene : used) {
    for (const std::vector<RveOutcome>& seed : outcomes.at(scene->file)) {
      for (const RveOutcome& o : seed) {
        csv << o.scene << ',' << o.seed << ',' << o.settling_window_s << ',' << o.grains << ',' << o.void_ratio << ','
            << o.mass_loss << ',' << o.critical << ',' << o.wall_s << '\n';
      }
    }
    const double e = spread(every_run(per_seed(outcomes, scene->file, &RveOutcome::void_ratio))).mean;
    const Spread m = spread(every_run(per_seed(outcomes, scene->file, &RveOutcome::mass_loss))),
                 c = spread(every_run(per_seed(outcomes, scene->file, &RveOutcome::critical)));
    print_to(md, "| %s | %s | %.0f | %.3f | %.1f %% (%.1f-%.1f) | %.2f (%.2f-%.2f) |\n", scene->file,
             scene->what, outcomes.at(scene->file).front().front().grains, e, 100 * m.mean, 100 * m.low,
             100 * m.high, c.mean, c.low, c.high);
  }
  md << "\n| trend (thesis) | measured | difference +- standard error | one run's scatter over its starts | verdict |\n"
     << "|---|---|---|---|---|\n";
  bool all_hold = true;
  for (const Trend* t : chosen) {
    const Difference d = t->of(outcomes);
    const std::string v = verdict(d, seeds);
    all_hold = all_hold && v == "holds";
    const std::string scatter = std::isnan(d.start_scatter) ? "-" : format_fixed(d.start_scatter, 4);
    print_to(md, "| %s | %s | %.4f +- %.4f | %s | %s |\n", t->statement, t->measure, d.value,
             d.standard_error, scatter.c_str(), v.c_str());
    out << t->statement << ": " << d.value << " +- " << d.standard_error;
    if (!std::isnan(d.start_scatter)) out << " (one run's scatter over its starts " << d.start_scatter << ")";
    out << ", " << v << '\n';
  }
  out << "wrote " << base << ".md and " << base << ".csv (run files in " << runs << ")\n";
  if (!options.check) return true;
  out << (all_hold ? "check passed: every trend reported holds\n" : "check failed: not every trend reported holds\n");
  return all_hold;
}

}  // namespace suffusion::training
