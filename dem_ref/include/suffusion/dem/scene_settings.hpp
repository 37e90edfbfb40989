// The dem_ref settings a `dem` scene stands for: materials, the preparation, the triaxial and
// suffusion tests, and the system of the scene's dispersed grains.
#pragma once

#include "suffusion/dem/dem_scene.hpp"
#include "suffusion/dem/sample_preparation.hpp"
#include "suffusion/dem/seepage_erosion.hpp"
#include "suffusion/dem/system.hpp"
#include "suffusion/dem/triaxial_test.hpp"

namespace suffusion::dem {

Material grain_material(const DemScene& scene);
Material wall_material(const DemScene& scene);
PreparationSettings preparation_settings(const DemScene& scene);
TriaxialSettings triaxial_settings(const DemScene& scene);
// All but the hydraulic-gradient path, which the caller gives. Throws SceneInputError for an
// unknown drag law.
ErosionSettings erosion_settings(const DemScene& scene);
// The start of every run, resumed or not (a checkpoint is restored into it). Throws
// SceneInputError for a time step above the stability limit.
DemSystem initial_system(const DemScene& scene);

}  // namespace suffusion::dem
