#include "suffusion/training/run_inputs.hpp"

#include "suffusion/common/bad_input.hpp"
#include "suffusion/training/element_run.hpp"
#include "suffusion/training/scene_files.hpp"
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
  for (const std::string& scene : sweep_scene_files(make_sweep(table))) load_dem_scene(scene);
}

}  // namespace

void check_run_inputs(const config::SceneTable& table) {
  const std::string& kind = table.schema().kind;
  if (kind == "element") check_element(table);
  if (kind == "sweep") check_sweep(table);
}

}  // namespace suffusion::training
