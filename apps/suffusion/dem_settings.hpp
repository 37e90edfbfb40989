// The dem_ref settings a `dem` scene stands for: materials, the preparation, the triaxial and
// suffusion tests, and the system of the scene's dispersed grains.
#pragma once

#include "suffusion/common/dem_scene.hpp"
#include "suffusion/dem/sample_preparation.hpp"
#include "suffusion/dem/seepage_erosion.hpp"
#include "suffusion/dem/system.hpp"
#include "suffusion/dem/triaxial_test.hpp"

namespace suffusion::cli {

dem::Material grain_material(const DemScene& scene);
dem::Material wall_material(const DemScene& scene);
dem::PreparationSettings preparation_settings(const DemScene& scene);
dem::TriaxialSettings triaxial_settings(const DemScene& scene);
dem::ErosionSettings erosion_settings(const DemScene& scene);
// The start of every run, resumed or not (a checkpoint is restored into it). Throws BadInput
// for a time step above the stability limit.
dem::DemSystem initial_system(const DemScene& scene);

}  // namespace suffusion::cli
