// Running a `dem` scene: the grains dispersed, the sample prepared stage by stage, the optional
// drained triaxial test; the run file (one series row per stage check and per triaxial
// output, the analysis of the prepared sample in /summary, checkpoints) and ParaView
// snapshots beside it. A run killed or stopped resumes from its last checkpoint.
#pragma once

#include <iosfwd>
#include <string>

#include "suffusion/common/dem_scene.hpp"
#include "suffusion/common/progress.hpp"

namespace suffusion::cli {

DemScene load_dem_scene(const std::string& file);

struct DemRunOptions {
  std::string run_file;         // the scene's when empty
  bool resume = false;          // continue the run file's checkpoint
  ProgressStyle progress = ProgressStyle::lines;
};

// Throws BadInput for a scene the DEM refuses (e.g. its time step above the stability
// limit) and std::runtime_error when a stage fails.
void run_dem_scene(const DemScene& scene, const DemRunOptions& options, std::ostream& out);

}  // namespace suffusion::cli
