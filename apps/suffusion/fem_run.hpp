// `suffusion fem`'s run of a `fem` scene: the dam run of fem_ref (suffusion/fem/dam_run.hpp),
// then PNG charts of the watched nodes' series and of the last output day's fines content and
// plastic shear strain beside the run file.
#pragma once

#include <iosfwd>
#include <string>

#include "suffusion/fem/fem_scene.hpp"
#include "suffusion/fem/dam_run.hpp"

namespace suffusion::cli {

FemScene load_fem_scene(const std::string& file);

using FemRunOptions = fem::DamRunOptions;

// Throws fem::StepFailure when a step fails below the smallest time step (the run file keeps
// every converged step up to its last checkpoint), BadInput for a scene the dam cannot be
// built from.
void run_fem_scene(const FemScene& scene, const FemRunOptions& options, std::ostream& out);

}  // namespace suffusion::cli
