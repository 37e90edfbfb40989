// Every scene kind the product reads, from the schemas each part declares: the predictor's
// `element` scenes and `element_params` files, dem_ref's `dem` scenes, fem_ref's `fem` scenes,
// the pipeline's `sweep` files, and the dam model's `dam` scenes and `dam_params` files.
#pragma once

#include "suffusion/common/config.hpp"

namespace suffusion::training {

const config::SchemaRegistry& scene_kinds();

}  // namespace suffusion::training
