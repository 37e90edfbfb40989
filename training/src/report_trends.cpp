#include "suffusion/training/report_trends.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <functional>
#include <map>
#include <ostream>
#include <set>

#include "print_to.hpp"
#include "suffusion/common/bad_input.hpp"
#include "suffusion/common/format.hpp"
#include "suffusion/training/replicate_mean.hpp"
#include "suffusion/training/rve_runs.hpp"
#include "suffusion/training/scene_files.hpp"

namespace suffusion::training {

namespace {

constexpr const char* scene_dir = "configs/scenes/rve/";
constexpr double start_step = 0.2;  // between the settling windows of two starts, relative to the scene's

struct Scene {
  const char* file;  // below scene_dir, without .toml; the trends and the tables name it so
  const char* what;  // its place in the design
};

const std::vector<Scene>& scenes() {
  static const std::vector<Scene> list{
      {"hk-table6-2-01", "i = 2, p = 50 kPa, eta = 0"},  {"hk-table6-2-03", "i = 4, p = 50 kPa, eta = 0"},
      {"hk-table6-2-05", "i = 12, p = 50 kPa, eta = 0"}, {"hk-table6-2-07", "i = 4, p = 150 kPa, eta = 0"},
      {"hk-table6-2-11", "i = 4, p = 50 kPa, eta = 0.75"}, {"t1-d0-cp50", "staged i, 50 kPa, eta = 0"},
      {"t2-d1-cp50-1", "staged i, 50 kPa, eta = 0.43"},  {"t4-d3-cp50-1", "staged i, 50 kPa, eta = -0.27"},
      {"t11-d0-cp150", "staged i, 150 kPa, eta = 0"},
      {"size-ratio-6/t1-d0-cp50", "staged i, 50 kPa, eta = 0, size ratio 6"},
      {"size-ratio-6/t2-d1-cp50-1", "staged i, 50 kPa, eta = 0.43, size ratio 6"},
      {"size-ratio-6/t4-d3-cp50-1", "staged i, 50 kPa, eta = -0.27, size ratio 6"},
  };
  return list;
}

using Runs = std::vector<std::vector<RveOutcome>>;  // [seed][start]
using Outcomes = std::map<std::string, Runs>;        // by scene
using BySeed = std::vector<std::vector<double>>;     // one measure of a scene's runs, [seed][start]

BySeed per_seed(const Outcomes& o, const std::string& scene, double RveOutcome::*measure) {
  BySeed v;
  for (const std::vector<RveOutcome>& starts : o.at(scene)) {
    v.emplace_back();
    for (const RveOutcome& r : starts) v.back().push_back(r.*measure);
  }
  return v;
}

std::vector<double> every_run(const BySeed& v) {
  std::vector<double> all;
  for (const std::vector<double>& starts : v) all.insert(all.end(), starts.begin(), starts.end());
  return all;
}

// Run by run, b - a, or f(a, b) in general.
BySeed combined(const BySeed& a, const BySeed& b, const std::function<double(double, double)>& f) {
  BySeed c = a;
  for (std::size_t s = 0; s < a.size(); ++s) {
    for (std::size_t k = 0; k < a[s].size(); ++k) c[s][k] = f(a[s][k], b[s][k]);
  }
  return c;
}

struct Difference {
  double value = 0.0, standard_error = 0.0;
  double start_scatter = 0.0;  // standard deviation of one run's difference over its starts; NaN for one start
};

// b - a of two independent sets.
Difference unpaired(const BySeed& a, const BySeed& b) {
  const ReplicateMean ma = replicate_mean(a), mb = replicate_mean(b);
  return {mb.mean - ma.mean, std::hypot(ma.standard_error, mb.standard_error),
          std::hypot(ma.start_scatter, mb.start_scatter)};
}

// b - a run by run (the same sample, and start, under two loads).
Difference paired(const BySeed& a, const BySeed& b) {
  const ReplicateMean m = replicate_mean(combined(a, b, [](double x, double y) { return y - x; }));
  return {m.mean, m.standard_error, m.start_scatter};
}

struct Trend {
  const char* key;        // its name on the command line
  const char* statement;  // as the thesis finds it, with the difference's sign it implies
  const char* measure;
  std::vector<std::string> scenes;  // the runs it compares
  double RveOutcome::*quantity;     // what it compares of them
  // > 0 where the thesis' trend holds; given the quantity of each scene, in the order listed.
  std::function<Difference(const std::vector<BySeed>&)> difference;

  // NaN where a run has no value (a critical gradient the rule did not find).
  Difference of(const Outcomes& o) const {
    std::vector<BySeed> values;
    for (const std::string& scene : scenes) values.push_back(per_seed(o, scene, quantity));
    for (const BySeed& v : values) {
      for (const double x : every_run(v)) {
        if (!std::isfinite(x)) return {NAN, NAN, NAN};
      }
    }
    return difference(values);
  }
};

Difference paired_second_minus_first(const std::vector<BySeed>& v) { return paired(v[0], v[1]); }

const std::vector<Trend>& trends() {
  constexpr auto loss = &RveOutcome::mass_loss;
  static const std::vector<Trend> list{
      {"gradient", "mass loss rises with the gradient (i = 2 -> 12)", "m_e(i=12) - m_e(i=2), paired",
       {"hk-table6-2-01", "hk-table6-2-05"}, loss, paired_second_minus_first},
      {"levels-off", "and levels off (rise per unit i, 2 -> 4 above 4 -> 12)",
       "(m_e(4) - m_e(2)) / 2 - (m_e(12) - m_e(4)) / 8, paired", {"hk-table6-2-01", "hk-table6-2-03", "hk-table6-2-05"},
       loss,
       [](const std::vector<BySeed>& v) {
         // per unit gradient
         const BySeed rise_2_to_4 = combined(v[0], v[1], [](double i2, double i4) { return (i4 - i2) / 2.0; });
         const BySeed rise_4_to_12 = combined(v[1], v[2], [](double i4, double i12) { return (i12 - i4) / 8.0; });
         return paired(rise_4_to_12, rise_2_to_4);
       }},
      {"mean-stress", "mass loss falls as the mean stress rises (p = 50 -> 150 kPa)", "m_e(50 kPa) - m_e(150 kPa), paired",
       {"hk-table6-2-07", "hk-table6-2-03"}, loss, paired_second_minus_first},
      {"eta", "anisotropic stress erodes more (eta = 0 -> 0.75)", "m_e(0.75) - m_e(0), paired",
       {"hk-table6-2-03", "hk-table6-2-11"}, loss, paired_second_minus_first},
      {"t2", "anisotropic stress erodes more (Table 3.1 T1 -> T2, eta = 0 -> 0.43; thesis 4.1 % -> 6.9 %)",
       "m_e(T2) - m_e(T1), paired", {"t1-d0-cp50", "t2-d1-cp50-1"}, loss, paired_second_minus_first},
      {"t4", "anisotropic stress erodes more (Table 3.1 T1 -> T4, eta = 0 -> -0.27; thesis 4.1 % -> 8.1 %)",
       "m_e(T4) - m_e(T1), paired", {"t1-d0-cp50", "t4-d3-cp50-1"}, loss, paired_second_minus_first},
      {"t2-r6", "anisotropic stress erodes more (T1 -> T2 at the thesis' size ratio 6, fines 0.30-0.33 mm)",
       "m_e(T2) - m_e(T1), paired", {"size-ratio-6/t1-d0-cp50", "size-ratio-6/t2-d1-cp50-1"}, loss, paired_second_minus_first},
      {"t4-r6", "anisotropic stress erodes more (T1 -> T4 at the thesis' size ratio 6, fines 0.30-0.33 mm)",
       "m_e(T4) - m_e(T1), paired", {"size-ratio-6/t1-d0-cp50", "size-ratio-6/t4-d3-cp50-1"}, loss, paired_second_minus_first},
      {"critical-gradient", "the critical gradient rises with the confining stress (T1 -> T11; thesis 0.45 -> 0.70)",
       "i_c(T11) - i_c(T1)", {"t1-d0-cp50", "t11-d0-cp150"}, &RveOutcome::critical,
       [](const std::vector<BySeed>& v) { return unpaired(v[0], v[1]); }},
  };
  return list;
}

// On one seed the starts alone would give an error: no verdict, the samples' scatter is unknown.
const char* verdict(const Difference& d, int seeds) {
  if (seeds == 1) return "one seed: no verdict";
  if (std::isnan(d.value)) return "a run without a value: no verdict";
  if (d.value > d.standard_error) return "holds";
  if (d.value < -d.standard_error) return "contradicted";
  return "unresolved";
}

// The trends named by `keys` (all when empty), in the list's order.
std::vector<const Trend*> selected_trends(const std::vector<std::string>& keys) {
  std::vector<const Trend*> chosen;
  for (const Trend& t : trends()) {
    if (keys.empty() || std::find(keys.begin(), keys.end(), t.key) != keys.end()) chosen.push_back(&t);
  }
  return chosen;
}

bool needed(const std::vector<const Trend*>& chosen, const std::string& scene) {
  return std::any_of(chosen.begin(), chosen.end(), [&](const Trend* t) {
    return std::find(t->scenes.begin(), t->scenes.end(), scene) != t->scenes.end();
  });
}

}  // namespace

std::vector<std::string> trend_keys() {
  std::vector<std::string> keys;
  for (const Trend& t : trends()) keys.push_back(t.key);
  return keys;
}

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
