// Scene files (of the kinds in scene_kinds.hpp) as the pipeline steps read them: the kind a step needs, or BadInput naming the
// file's kind.
#pragma once

#include <string>

#include "suffusion/common/config.hpp"
#include "suffusion/dem/dem_scene.hpp"

namespace suffusion::training {

// The validated scene in `file`; BadInput when it is of another kind.
config::SceneTable load_kind(const std::string& file, const std::string& kind);
// The `dem` scene in `file`.
DemScene load_dem_scene(const std::string& file);

}  // namespace suffusion::training
