#include "suffusion/training/scene_files.hpp"

#include "suffusion/common/bad_input.hpp"
#include "suffusion/training/scene_kinds.hpp"

namespace suffusion::training {

config::SceneTable load_kind(const std::string& file, const std::string& kind) {
  config::SceneTable table = config::load_scene(file, scene_kinds());
  if (table.schema().kind != kind) {
    throw BadInput(file + " is a '" + table.schema().kind + "' file; a '" + kind + "' file is needed here");
  }
  return table;
}

DemScene load_dem_scene(const std::string& file) { return make_dem_scene(load_kind(file, "dem")); }

}  // namespace suffusion::training
