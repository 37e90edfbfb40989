// Running an element scene with the predictor and storing the result: the parameter set, the
// integration, the run file (series + summary) and the summary printed by `suffusion predict`.
#pragma once

#include <iosfwd>
#include <string>

#include "suffusion/common/element_scene.hpp"
#include "suffusion/common/run_file.hpp"
#include "suffusion/predictor/element_integrators.hpp"

namespace suffusion::cli {

enum class Integrator { rk4, cvode };

// The predictor's parameters for `scene`: the thesis Table 6.4 sets (erosion law and
// critical-state model) with the scene's sample, stresses and permeability.
ElementParams element_params(const ElementScene& scene);

ElementSeries run_element(const ElementScene& scene, Integrator integrator);

// Writes the series and summary to `file` (replacing it).
void write_element_run(const std::string& file, const ElementScene& scene, const ElementSeries& series,
                       const std::string& integrator_name);

void print_prediction(const ElementSeries& series, std::ostream& out);

}  // namespace suffusion::cli
