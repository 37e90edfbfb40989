// The `dam` scene: the dam reduced-order model (suffusion/dam.h) of a dam_params file under a
// head history, for `suffusion predict`. Keys, units and ranges are declared once in
// dam_scene.cpp; `suffusion keys dam` prints them. The struct holds them in SI.
#pragma once

#include <string>
#include <vector>

#include "suffusion/common/config.hpp"
#include "suffusion/common/piecewise_linear.hpp"

namespace suffusion {

struct DamScene {
  std::string name;
  std::string description;
  std::string params_file;  // the dam_params file, its path resolved against the scene file's folder
  PiecewiseLinear head_m;   // h(t) [m], t in s: linear between readings, held outside them
  double duration_s = 0.0;
  double output_interval_s = 0.0;
  std::string run_file;
  std::string scene_toml;  // the scene file, verbatim (provenance)
};

namespace config {
const SceneSchema& dam_schema();
}

// The typed scene from a table validated against dam_schema().
DamScene make_dam_scene(const config::SceneTable& table);

// The rows of the run file: every output_interval from 0, and the duration.
std::vector<double> dam_output_times_s(const DamScene& scene);

}  // namespace suffusion
