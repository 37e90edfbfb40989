#include "fem_run.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <iostream>
#include <ostream>

#include "commands.hpp"
#include "suffusion/predictor/conventions.hpp"
#include "suffusion/training/chart.hpp"
#include "suffusion/training/scene_files.hpp"

namespace suffusion::cli {

namespace {

// PNG charts beside the run file: the watched nodes' series, and the fields of the last output
// day at the corner nodes.
void draw_dam_charts(const std::string& scene_name, const fem::DamRunResult& run, std::ostream& out) {
  std::vector<double> days(run.t_s.size());
  std::transform(run.t_s.begin(), run.t_s.end(), days.begin(), [](double s) { return s / units::day; });
  std::filesystem::path base = run.run_file;
  base.replace_extension();
  training::Chart fines{scene_name + ": fines content at the watched nodes", "time [d]", "f_c [-]", false, false, {},
                        "top right"};
  training::Chart settlement{scene_name + ": settlement at the watched nodes", "time [d]", "settlement [mm]", false,
                             false, {}, "top left"};
  for (std::size_t k = 0; k < run.watched.size(); ++k) {
    fines.series.push_back({run.watched[k], days, run.fines_content[k]});
    std::vector<double> mm = run.settlement_m[k];
    for (double& v : mm) v *= 1e3;
    settlement.series.push_back({run.watched[k], days, mm});
  }
  training::draw_png(fines, base.string() + "-fines.png");
  training::draw_png(settlement, base.string() + "-settlement.png");
  if (run.corner_fines_content.empty()) return;
  const std::string day = std::to_string(static_cast<int>(std::lround(run.t_s.back() / units::day)));
  auto draw_map = [&](const std::string& title, const std::string& label, const std::vector<double>& value,
                      const std::string& png_path) {
    training::draw_field_png({scene_name + ": " + title, "x [m]", "y [m]", label, run.corner_x_m, run.corner_y_m, value},
                             png_path);
  };
  draw_map("fines content at day " + day, "f_c", run.corner_fines_content, base.string() + "-fines-map.png");
  draw_map("plastic shear strain at day " + day, "eps_d^p", run.corner_plastic_shear_strain,
           base.string() + "-shear-map.png");
  out << "charts       " << base.string() << "-{fines,settlement,fines-map,shear-map}.png\n";
}

}  // namespace

FemScene load_fem_scene(const std::string& file) { return make_fem_scene(training::load_kind(file, "fem")); }

void run_fem_scene(const FemScene& scene, const FemRunOptions& options, std::ostream& out) {
  fem::DamRunResult run;
  try {
    run = fem::run_dam(scene, options, out, std::cerr);
  } catch (const fem::DamSceneError& error) {
    throw BadInput(error.what());
  }
  draw_dam_charts(scene.name, run, out);
  out << "run file     " << run.run_file << '\n';
}

}  // namespace suffusion::cli
