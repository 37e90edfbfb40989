// `suffusion predict` on a `dam` scene: the dam model of the scene's dam_params file stepped
// through its head history, into a run file with PNG charts beside it.
#pragma once

#include <iosfwd>
#include <string>

#include "suffusion/element_files/dam_scene.hpp"

namespace suffusion::cli {

// Predicts `scene` with the parameter file `params_option` (empty: the scene's `params`) and
// writes the run file `run_file`, RUN-settlement.png and RUN-fines.png; prints a summary to
// `out`. The model starts at the head of day 0 and steps to every head reading and every output
// time, the head linear between readings. A head outside the set's calibrated range is flagged in
// the series' flags, not refused.
void predict_dam(const DamScene& scene, const std::string& params_option, const std::string& run_file,
                 std::ostream& out);

}  // namespace suffusion::cli
