#include "suffusion/training/run_inputs.hpp"

#include "suffusion/common/bad_input.hpp"
#include "suffusion/element_files/dam_params_file.hpp"
#include "suffusion/element_files/dam_scene.hpp"
#include "suffusion/training/element_run.hpp"
#include "suffusion/training/scene_files.hpp"
#include "suffusion/training/scene_kinds.hpp"
#include "suffusion/training/sweep_cases.hpp"

namespace suffusion::training {

namespace {

void check_element(const config::SceneTable& table) {
  const ElementScene scene = make_element_scene(table);
  ElementParamsFile set;
  try {
    set = load_params("", scene);
  } catch (const config::ConfigError& error) {
    std::vector<config::Diagnostic> diagnostics{table.diagnose(
        "parameters", "key 'parameters' = \"" + scene.parameters_file + "\": the parameter file it names is refused:")};
    diagnostics.insert(diagnostics.end(), error.diagnostics().begin(), error.diagnostics().end());
    throw config::ConfigError(std::move(diagnostics));
  } catch (const BadInput& error) {
    throw config::ConfigError({table.diagnose("parameters", "key 'parameters' = \"" + scene.parameters_file +
                                                                "\": " + error.what())});
  }
  element_params(scene, set);
}

void check_sweep(const config::SceneTable& table) {
  for (const std::string& scene : sweep_scene_files(make_sweep(table))) {
    const config::SceneTable run = config::load_scene(scene, scene_kinds());
    if (run.schema().kind != "dem" && run.schema().kind != "fem") {
      throw BadInput(scene + " is a '" + run.schema().kind + "' file; a sweep runs 'dem' and 'fem' scenes");
    }
  }
}

void check_dam(const config::SceneTable& table) {
  const DamScene scene = make_dam_scene(table);
  try {
    read_dam_params_file(scene.params_file);
  } catch (const config::ConfigError& error) {
    std::vector<config::Diagnostic> diagnostics{table.diagnose(
        "params", "key 'params' = \"" + scene.params_file + "\": the parameter file it names is refused:")};
    diagnostics.insert(diagnostics.end(), error.diagnostics().begin(), error.diagnostics().end());
    throw config::ConfigError(std::move(diagnostics));
  } catch (const BadInput& error) {
    throw config::ConfigError({table.diagnose("params", "key 'params' = \"" + scene.params_file + "\": " + error.what())});
  }
}

}  // namespace

void check_run_inputs(const config::SceneTable& table) {
  const std::string& kind = table.schema().kind;
  if (kind == "element") check_element(table);
  if (kind == "sweep") check_sweep(table);
  if (kind == "dam") check_dam(table);
}

}  // namespace suffusion::training
