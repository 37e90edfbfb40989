// `suffusion fem SCENE [--out FILE.h5] [--resume]`: runs a `fem` scene (the dam half model of
// thesis §7.4) with the five-field seepage-erosion FEM.
#include <iostream>

#include "commands.hpp"
#include "fem_run.hpp"

namespace suffusion::cli {

namespace {
struct FemOptions {
  std::string scene_file;
  std::string out;
  bool resume = false;
};
}  // namespace

void add_fem(CLI::App& app, const GlobalOptions& global, int& exit_code) {
  auto* command = app.add_subcommand("fem", "run a `fem` scene: seepage, erosion and deformation of a dam's foundation");
  auto options = std::make_shared<FemOptions>();
  command->add_option("scene", options->scene_file, "scene file (TOML, kind = \"fem\")")->required();
  command->add_option("-o,--out", options->out, "run file (.h5; default from the scene)");
  command->add_flag("--resume", options->resume, "continue an interrupted run from the checkpoint in its run file");
  command->footer("Example: suffusion fem configs/scenes/fem/dam-coarse.toml\n"
                  "         suffusion fem configs/scenes/fem/dam-fine.toml --resume");
  command->callback([options, &global, &exit_code] {
    check_run_file_option("fem", options->out);
    const FemScene scene = load_fem_scene(options->scene_file);
    std::cout << "scene        " << scene.name << " (" << options->scene_file << ")" << std::endl;
    FemRunOptions run;
    run.run_file = options->out;
    run.resume = options->resume;
    run.progress = global.quiet ? ProgressStyle::quiet : ProgressStyle::lines;
    run_fem_scene(scene, run, std::cout);
    exit_code = exit_ok;
  });
}

}  // namespace suffusion::cli
