// Running a `fem` scene: the dam half model (dam_scene.hpp) meshed, its geostatic state, the
// undrained start, then adaptive backward-Euler steps of the five-field erosion model to the
// scene's duration under its head history. Outputs: the run file (the head and the seepage
// discharge; at each watched point settlement, horizontal displacement, piezometer head, f_c,
// gradient and stresses; the fines budget, Newton's effort; summaries of dam_metrics.hpp; checkpoints every
// output.checkpoint_steps steps, so that a killed run resumes), and one XDMF + HDF5 pair of
// fields per output time beside it (and of the last converged state when a step cannot be
// taken).
#pragma once

#include <array>
#include <iosfwd>
#include <string>
#include <vector>

#include "suffusion/fem/fem_scene.hpp"
#include "suffusion/common/progress.hpp"
#include "suffusion/fem/dam_scene.hpp"

namespace suffusion::fem {

struct DamRunOptions {
  std::string run_file;  // the scene's when empty
  bool resume = false;   // continue the run file's checkpoint
  ProgressStyle progress = ProgressStyle::lines;
};

// What a finished run leaves for its charts.
struct DamRunResult {
  std::string run_file;
  std::vector<double> t_s;  // the rows of the series, over the whole run
  std::vector<std::string> watched;                                // the watched points' names
  std::vector<std::vector<double>> fines_content, settlement_m;    // per watched point
  // At the corner nodes, the fields of this process' last output day (empty if it had none).
  std::vector<double> corner_x_m, corner_y_m, corner_fines_content, corner_plastic_shear_strain;
};

// Prints the run's milestones (mesh, fields written, the fines budget, wall time) to `out`,
// its progress and the notes of long Newton iterations to `progress_out`. Throws StepFailure
// when a step fails below the smallest time step (the run file keeps every converged step up
// to its last checkpoint), DamSceneError for a scene the dam cannot be built from.
DamRunResult run_dam(const FemScene& scene, const DamRunOptions& options, std::ostream& out,
                     std::ostream& progress_out);

}  // namespace suffusion::fem
