// Running a `fem` scene: the dam half model meshed, its geostatic state, the undrained start,
// then adaptive backward-Euler steps of the five-field erosion model to the scene's duration.
// Outputs: the run file (series at the slope crest, slope toe and seepage point, the fines
// budget, Newton's effort; checkpoints every output.checkpoint_steps steps, so that a killed
// run resumes), one XDMF + HDF5 pair of fields per output time beside it (and of the last
// converged state when a step cannot be taken), and PNG charts of the node series and of the
// final fines content and plastic shear strain.
#pragma once

#include <iosfwd>
#include <string>

#include "suffusion/common/fem_scene.hpp"
#include "suffusion/common/progress.hpp"

namespace suffusion::cli {

FemScene load_fem_scene(const std::string& file);

struct FemRunOptions {
  std::string run_file;  // the scene's when empty
  bool resume = false;   // continue the run file's checkpoint
  ProgressStyle progress = ProgressStyle::lines;
};

// Throws std::runtime_error when a step fails below the smallest time step (the run file
// keeps every converged step up to its last checkpoint).
void run_fem_scene(const FemScene& scene, const FemRunOptions& options, std::ostream& out);

}  // namespace suffusion::cli
