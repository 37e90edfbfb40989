// Fuzz target: any bytes as a scene or parameter file of any kind the product reads. Each is
// validated and, when valid, made into its scene; a refusal is a ConfigError or BadInput, and
// anything else (a crash, another exception, a hang, a leak) is a defect.
#include <cstddef>
#include <cstdint>
#include <string>

#include "suffusion/common/bad_input.hpp"
#include "suffusion/common/config.hpp"
#include "suffusion/dem/dem_scene.hpp"
#include "suffusion/element_files/element_params_file.hpp"
#include "suffusion/element_files/element_scene.hpp"
#include "suffusion/fem/fem_scene.hpp"
#include "suffusion/element_files/dam_params_file.hpp"
#include "suffusion/element_files/dam_scene.hpp"
#include "suffusion/training/scene_kinds.hpp"
#include "suffusion/training/sweep_file.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace suffusion;
  try {
    const config::SceneTable table =
        config::parse_scene(std::string(reinterpret_cast<const char*>(data), size), "fuzz.toml", training::scene_kinds());
    const std::string& kind = table.schema().kind;
    if (kind == "element") make_element_scene(table);
    if (kind == "element_params") make_element_params(table);
    if (kind == "dem") make_dem_scene(table);
    if (kind == "fem") make_fem_scene(table);
    if (kind == "sweep") make_sweep(table);
    if (kind == "dam") make_dam_scene(table);
    if (kind == "dam_params") make_dam_params(table);
  } catch (const config::ConfigError&) {
  } catch (const BadInput&) {
  }
  return 0;
}
