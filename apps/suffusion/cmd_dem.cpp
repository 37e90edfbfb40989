// `suffusion dem SCENE [--out FILE.h5] [--resume] [--fidelity F] [--seed N] [--settling-window S]`: prepares the DEM
// sample of a `dem` scene and runs its test, writing the run file and ParaView snapshots.
#include <iostream>

#include "commands.hpp"
#include "suffusion/dem/run_driver.hpp"
#include "suffusion/predictor/gradient_schedule.hpp"
#include "suffusion/training/scene_files.hpp"

namespace suffusion::cli {

namespace {
struct DemOptions {
  std::string scene_file;
  std::string out;
  bool resume = false;
  std::int64_t fidelity = -1;  // -1: the scene's
  std::int64_t seed = -1;     // -1: the scene's
  double settling_window_s = -1.0;  // < 0: the scene's
};

// The scene's schedule of the hydraulic gradient (the predictor's), as the path the DEM's
// suffusion test follows.
dem::HydraulicGradientPath gradient_path(const DemScene& scene) {
  const GradientSchedule schedule = scene.schedule == "constant"
                                        ? GradientSchedule::constant(scene.constant_gradient)
                                        : GradientSchedule::cfd_dem_staged(scene.stage_duration_s);
  return [schedule](double time_s) { return schedule.at(time_s); };
}
}  // namespace

void add_dem(CLI::App& app, const GlobalOptions& global, int& exit_code) {
  auto* command = app.add_subcommand("dem", "prepare a DEM sample (and test it) as a `dem` scene says");
  auto options = std::make_shared<DemOptions>();
  command->add_option("scene", options->scene_file, "scene file (TOML, kind = \"dem\")")->required();
  command->add_option("-o,--out", options->out, "run file (.h5; default from the scene)");
  command->add_flag("--resume", options->resume,
                    "continue an interrupted run from the checkpoint in its run file");
  command->add_option("--fidelity", options->fidelity,
                      "run the scene with F times its coarse grains (overrides sample.fidelity)");
  command->add_option("--seed", options->seed, "the grain dispersal's seed (overrides the scene's seed)")
      ->check(CLI::Range(std::int64_t{0}, std::int64_t{2147483647}));
  command->add_option("--settling-window", options->settling_window_s,
                      "the gravity balance's settling window in s (overrides preparation.settling_window; 0: "
                      "settling not judged); a resumed run needs the same")
      ->check(CLI::Range(0.0, 1e3));
  command->footer("Example: suffusion dem configs/scenes/dem/rve-small.toml\n"
                  "         suffusion dem configs/scenes/rve/t1-d0-cp50.toml --fidelity 4\n"
                  "         suffusion dem configs/scenes/dem/t1-d0-cp50-full.toml --resume");
  command->callback([options, &global, &exit_code] {
    check_run_file_option("dem", options->out);
    DemScene scene = training::load_dem_scene(options->scene_file);
    if (options->fidelity != -1) {
      if (options->fidelity < 1 || options->fidelity > 1000) {
        throw BadInput("dem: --fidelity " + std::to_string(options->fidelity) + ": accepted 1 to 1000");
      }
      scene = at_fidelity(scene, options->fidelity);
    }
    if (options->seed >= 0) scene.seed = options->seed;
    if (options->settling_window_s >= 0.0) scene.settling_window_s = options->settling_window_s;
    std::cout << "scene        " << scene.name << " (" << options->scene_file << ")" << std::endl;
    dem::DemRunOptions run;
    run.run_file = options->out;
    run.resume = options->resume;
    run.progress = global.quiet ? ProgressStyle::quiet : ProgressStyle::lines;
    run.gradient = gradient_path(scene);
    try {
      dem::run_dem_scene(scene, run, std::cout);
    } catch (const dem::SceneInputError& error) {
      throw BadInput(error.what());
    }
    exit_code = exit_ok;
  });
}

}  // namespace suffusion::cli
