// The `dem` scene: a gap-graded RVE prepared by the DEM (thesis §3.2.2: dispersal, compression,
// servo to the stresses of thesis Table 3.1, gravity balance) and, optionally, a
// strain-controlled drained triaxial test on it. Parameters default to thesis Tables 3.1-3.2.
//
// Keys, units and ranges are declared once in dem_scene.cpp; `suffusion keys dem` prints them.
// The struct holds them in SI; dem_ref's types are filled from it where the run starts.
#pragma once

#include <cstdint>
#include <optional>
#include <string>

#include "suffusion/common/config.hpp"

namespace suffusion {

struct DemScene {
  std::string name;
  std::string description;
  std::int64_t seed = 0;
  std::int64_t threads = 1;

  // Grading (thesis §3.2.1), by number uniform within each fraction.
  double coarse_diameter_min_m = 0.0, coarse_diameter_max_m = 0.0;
  double fine_diameter_min_m = 0.0, fine_diameter_max_m = 0.0;
  double fines_content = 0.0;            // by mass
  double density_kg_m3 = 0.0;
  std::int64_t coarse_grains = 0;        // the key's value times the fidelity
  std::int64_t fidelity = 1;             // sample.fidelity or --fidelity
  double initial_solid_fraction = 0.0;   // of the dispersal box
  double initial_height_to_width = 0.0;

  // Contact materials (thesis Table 3.2).
  double young_modulus_Pa = 0.0, poisson_ratio = 0.0, friction = 0.0, restitution = 0.0, rolling_friction = 0.0;
  double wall_young_modulus_Pa = 0.0, wall_poisson_ratio = 0.0, wall_friction = 0.0;

  double time_step_s = 0.0;
  double rayleigh_fraction = 0.0;

  double axial_stress_Pa = 0.0;          // sigma_a (z), compression positive
  double radial_stress_Pa = 0.0;         // sigma_r (x, y)
  std::optional<double> isotropic_stress_Pa;  // of the consolidation before the loading; none: sigma_r

  double precompression_stress_Pa = 0.0;
  double preparation_friction = 0.0;     // grain-grain, during the preparation stages
  double servo_max_speed_m_s = 0.0;
  double gravity_m_s2 = 0.0;
  double gravity_balance_min_time_s = 0.0;
  double settling_window_s = 0.0;        // of the gravity balance; 0: settling not judged
  double settling_tolerance = 0.0;       // relative change of the coordination number per window
  double stress_tolerance = 0.0;
  double unbalanced_force_ratio = 0.0;
  double kinetic_energy_ratio = 0.0;
  double stage_max_time_s = 0.0;
  std::int64_t check_interval = 0;       // steps

  enum class Test { none, drained_triaxial, suffusion };
  Test test = Test::none;
  double axial_strain_rate_1_s = 0.0;
  double final_axial_strain = 0.0;
  double triaxial_servo_max_speed_m_s = 0.0;

  // The suffusion test (test.type = "suffusion").
  std::string fluid_model;               // "seepage", "navier_stokes"
  std::string drag_law;                  // "gidaspow_lu", "ergun", "wen_yu", "di_felice"
  double fluid_density_kg_m3 = 0.0, fluid_viscosity_Pa_s = 0.0;
  std::string schedule;                  // "cfd_dem_staged" or "constant"
  double stage_duration_s = 0.0;         // of cfd_dem_staged
  double constant_gradient = 0.0;
  double erosion_duration_s = 0.0;
  double fluid_cell_m = 0.0;
  std::int64_t void_fraction_smoothing = 0;
  std::int64_t dem_steps_per_fluid_step = 0;
  double sieve_opening_m = 0.0, sieve_pitch_m = 0.0;
  double surface_layer_m = 0.0;

  std::int64_t output_interval = 0;      // steps between series rows of the triaxial test,
                                         // fluid steps between those of the suffusion test
  std::int64_t snapshots = 0;            // ParaView snapshots of the triaxial test (besides
                                         // one at the end of each preparation stage)
  double checkpoint_interval_s = 0.0;    // wall-clock seconds between checkpoints
  std::string run_file;
  std::string scene_toml;
};

namespace config {
const SceneSchema& dem_schema();
}

DemScene make_dem_scene(const config::SceneTable& table);

// The scene with `fidelity` times the coarse grains of its sample.coarse_grains (1 to 1000;
// std::invalid_argument otherwise).
DemScene at_fidelity(DemScene scene, std::int64_t fidelity);

}  // namespace suffusion
