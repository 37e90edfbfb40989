#include "suffusion/training/scene_kinds.hpp"

#include "suffusion/dem/dem_scene.hpp"
#include "suffusion/element_files/dam_params_file.hpp"
#include "suffusion/element_files/dam_scene.hpp"
#include "suffusion/element_files/element_params_file.hpp"
#include "suffusion/element_files/element_scene.hpp"
#include "suffusion/fem/fem_scene.hpp"
#include "suffusion/monitor/monitor_config.hpp"
#include "suffusion/training/sweep_file.hpp"

namespace suffusion::training {

const config::SchemaRegistry& scene_kinds() {
  static const config::SchemaRegistry kinds = {&config::element_schema(), &config::element_params_schema(),
                                               &config::dem_schema(), &config::fem_schema(),
                                               &config::sweep_schema(), &config::dam_schema(),
                                               &config::dam_params_schema(), &monitor::config::monitor_schema()};
  return kinds;
}

}  // namespace suffusion::training
