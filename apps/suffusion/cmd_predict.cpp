// `suffusion predict SCENE`: validates the scene and prints what it will run. The element
// model that computes the prediction arrives with the predictor library.
#include <iostream>

#include "commands.hpp"
#include "scene_summary.hpp"
#include "suffusion/common/config.hpp"
#include "suffusion/common/element_scene.hpp"

namespace suffusion::cli {

void add_predict(CLI::App& app, int& exit_code) {
  auto* command = app.add_subcommand(
      "predict", "validate a scene and print its summary (the erosion model is not built yet)");
  auto scene_file = std::make_shared<std::string>();
  command->add_option("scene", *scene_file, "scene file (TOML)")->required();
  command->footer("Example: suffusion predict configs/default.toml");
  command->callback([scene_file, &exit_code] {
    const config::SceneTable table = config::load_scene(*scene_file);
    print_summary(make_element_scene(table), *scene_file, std::cout);
    std::cout << "scene valid; the element model is not built yet, nothing was predicted\n";
    exit_code = exit_ok;
  });
}

}  // namespace suffusion::cli
