// The checks a run makes of its inputs before it starts, beyond the scene's schema, so that
// `suffusion check` makes them too: an element scene's parameter file (it exists, is an
// `element_params` file, and the set with the scene passes the predictor's check); a sweep's
// pattern expanded to its scenes, each a valid `dem` scene. The reference solvers' own setup
// checks (the DEM's time step against the packed grains' Rayleigh step) need their sample and
// are made when the run starts.
#pragma once

#include "suffusion/common/config.hpp"

namespace suffusion::training {

// Throws config::ConfigError or BadInput naming the problem.
void check_run_inputs(const config::SceneTable& table);

}  // namespace suffusion::training
