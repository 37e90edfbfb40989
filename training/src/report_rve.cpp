#include "suffusion/training/report_rve.hpp"

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <map>
#include <ostream>

#include "print_to.hpp"
#include "suffusion/common/bad_input.hpp"

namespace suffusion::training {

namespace {

struct ThesisValues {
  const char* mass_loss;  // final mass loss, text of §3.3.1 ("-": only in Fig 3.9)
  const char* critical;   // critical gradient, text of §3.3.3
};

const std::map<std::string, ThesisValues>& thesis_values() {
  static const std::map<std::string, ThesisValues> values{
      {"t1-d0-cp50", {"4.1 %", "0.45"}},  {"t2-d1-cp50-1", {"6.9 %", "0.62"}}, {"t4-d3-cp50-1", {"8.1 %", "0.38"}},
      {"t11-d0-cp150", {"-", "0.70"}},    {"t12-d1-cp150-1", {"-", "-"}},
  };
  return values;
}

}  // namespace

void report_rve(const EnsembleOptions& options, std::ostream& out, std::ostream& progress) {
  const int seeds = options.seeds;
  const std::int64_t fidelity = options.fidelity;
  const std::string& out_dir = options.out_dir;
  std::vector<std::string> scenes;
  for (const auto& entry : std::filesystem::directory_iterator("configs/scenes/rve")) {
    const std::string name = entry.path().filename().string();
    if (name.rfind("t", 0) == 0 && entry.path().extension() == ".toml") scenes.push_back(entry.path().string());
  }
  std::sort(scenes.begin(), scenes.end());
  if (scenes.empty()) throw BadInput("report rve: no scenes configs/scenes/rve/t*.toml (run from the repository root)");
  const std::string runs = "runs/rve";
  std::filesystem::create_directories(runs);
  std::vector<RveRun> list;
  for (const std::string& file : scenes) {
    for (int seed = 1; seed <= seeds; ++seed) list.push_back({file, seed, std::nullopt});
  }
  const std::vector<RveOutcome> outcomes =
      run_rves(list, fidelity, runs, options.processes, "rve-fidelity" + std::to_string(fidelity), options.resume,
               progress);
  const std::string base = out_dir + "/rve-table3-1" + (fidelity == 1 ? "" : "-fidelity" + std::to_string(fidelity));
  std::ofstream csv(base + ".csv");
  csv << "scene,seed,grains,prepared_void_ratio,final_mass_loss_ratio,critical_gradient,erosion_constant_1_m,wall_s,"
         "erosion_wall_s_per_simulated_s\n";
  csv.precision(17);
  for (const RveOutcome& o : outcomes) {
    csv << o.scene << ',' << o.seed << ',' << o.grains << ',' << o.void_ratio << ',' << o.mass_loss << ','
        << o.critical << ',' << o.lambda << ',' << o.wall_s << ',' << o.erosion_wall_per_simulated << '\n';
  }
  std::ofstream md(base + ".md");
  md << "| scene | seeds | grains | e prepared | final mass loss (thesis) | critical gradient (thesis) | lambda_e [1/m] | "
        "wall s per run | erosion: wall s per simulated s |\n"
     << "|---|---|---|---|---|---|---|---|---|\n";
  for (std::size_t k = 0; k < outcomes.size(); k += static_cast<std::size_t>(seeds)) {
    std::vector<double> e, loss, critical, lambda, wall, rate;
    for (std::size_t r = k; r < k + static_cast<std::size_t>(seeds); ++r) {
      e.push_back(outcomes[r].void_ratio);
      loss.push_back(outcomes[r].mass_loss);
      critical.push_back(outcomes[r].critical);
      lambda.push_back(outcomes[r].lambda);
      wall.push_back(outcomes[r].wall_s);
      rate.push_back(outcomes[r].erosion_wall_per_simulated);
    }
    const Spread m = spread(loss);
    const ThesisValues& t = thesis_values().at(outcomes[k].scene);
    print_to(md, "| %s | %d | %.0f | %.3f | %.1f %% (%.1f-%.1f) (%s) | %.2f (%s) | %.0f | %.0f | %.0f |\n",
             outcomes[k].scene.c_str(), seeds, outcomes[k].grains, spread(e).mean, 100 * m.mean, 100 * m.low,
             100 * m.high, t.mass_loss, spread(critical).mean, t.critical, spread(lambda).mean, spread(wall).mean,
             spread(rate).mean);
  }
  out << "wrote " << base << ".md and " << base << ".csv (run files in " << runs << ")\n";
}

}  // namespace suffusion::training
