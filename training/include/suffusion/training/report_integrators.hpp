// The `report integrators` step: the speed-versus-accuracy chart of the element integrators.
// Each integrator and setting runs the scene repeatedly (the best wall time of the repeats
// counts); its error is the largest difference in mass loss ratio from a CVODE run at rtol 1e-12
// over the reference's rows (a run that failed earlier holds its last value). Rows every 10 min,
// so that fixed steps up to 10 min are not cut by the output times.
#pragma once

#include <iosfwd>
#include <string>

#include "suffusion/element_files/element_scene.hpp"
#include "suffusion/predictor/element_model.hpp"

namespace suffusion::training {

// Runs `model` over `scene`'s schedule and end time with every integrator and setting, writes
// OUT_DIR/integrators-SCENE.csv and .png, and prints each measurement and the files written to
// `out`. Throws BadInput when the CSV cannot be written.
void report_integrators(const ElementModel& model, const ElementScene& scene, const std::string& out_dir,
                        std::ostream& out);

}  // namespace suffusion::training
