// Running a `dem` scene: the grains dispersed, the sample prepared stage by stage, the optional
// drained triaxial or suffusion test; the run file (one series row per stage check and per test
// output, the analysis of the prepared sample in /summary, checkpoints) and ParaView
// snapshots beside it. A run killed or stopped resumes from its last checkpoint. Library
// `suffusion::dem_run` (the scene schema and run files of common/ over suffusion::dem).
#pragma once

#include <iosfwd>
#include <string>

#include "suffusion/dem/dem_scene.hpp"
#include "suffusion/common/progress.hpp"
#include "suffusion/dem/scene_input_error.hpp"
#include "suffusion/dem/seepage_erosion.hpp"

namespace suffusion::dem {

struct DemRunOptions {
  std::string run_file;         // the scene's when empty
  bool resume = false;          // continue the run file's checkpoint
  ProgressStyle progress = ProgressStyle::lines;
  // The suffusion test's i(t): the caller adapts the scene's schedule (erosion.schedule).
  HydraulicGradientPath gradient;
};

// Throws SceneInputError for a scene the DEM refuses (e.g. its time step above the stability
// limit) or a checkpoint it cannot resume, and std::runtime_error when a stage fails.
void run_dem_scene(const DemScene& scene, const DemRunOptions& options, std::ostream& out);

}  // namespace suffusion::dem
