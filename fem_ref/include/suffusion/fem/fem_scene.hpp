// The `fem` scene: the dam-on-foundation half model of thesis §7.4 (Fig 7.2, Table 7.1) solved
// by fem_ref's five-field erosion model: seepage from the ground surface toward a seepage point
// at the foundation bottom under a head history, erosion of the fines where the flow is fast,
// series at watched points (a dam monitor's settlement points and piezometers), fields at given
// days.
//
// Keys, units and ranges are declared once in fem_scene.cpp; `suffusion keys fem` prints them.
// The struct holds them in SI.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "suffusion/common/config.hpp"
#include "suffusion/common/piecewise_linear.hpp"
#include "suffusion/predictor/critical_state.hpp"
#include "suffusion/predictor/erosion_residual_fines.hpp"
#include "suffusion/predictor/permeability.hpp"

namespace suffusion {

struct FemScene {
  std::string name;
  std::string description;
  std::int64_t threads = 1;

  // Geometry (thesis §7.4) and mesh.
  double length_m = 0.0, foundation_height_m = 0.0, dam_height_m = 0.0;
  double crest_half_width_m = 0.0, slope_run_per_rise = 0.0;
  double element_size_m = 0.0;
  double toe_x_m() const { return crest_half_width_m + slope_run_per_rise * dam_height_m; }  // the slope's toe

  // Seepage point: bottom nodes with x <= seepage_width_m, held at the excess pore pressure of
  // a head below the ground surface's: head_drop_m [m] against time [s], linear between its
  // points, held outside them (one point: a constant head, seepage.head_drop).
  double seepage_width_m = 0.0;
  PiecewiseLinear head_drop_m;

  // Soil (Table 7.1).
  double young_modulus_Pa = 0.0, poisson_ratio = 0.0;
  double lateral_stress_ratio = 0.0;  // K_0 of the initial geostatic stress
  bool suffusion_strains = true;      // strains of erosion from the critical-state model
  bool critical_state_skeleton = false;  // its response to loading too (else linear elasticity)
  CriticalStateParams critical_state;    // of both ([critical_state]; the dam's: thesis Table 7.1)
  double solid_density_kg_m3 = 0.0, fluid_density_kg_m3 = 0.0;
  double initial_porosity = 0.0, initial_fines_content = 0.0;
  std::string permeability_law;       // "porosity" (Eq 7.10) or "fines_content" (Eq 6.16)
  double permeability_m_s = 0.0;      // k_0
  double porosity_exponent = 0.0, solid_fraction_exponent = 0.0, pore_geometry_index = 0.0;

  // Erosion (Eq 7.42 with f_c - f_rhs).
  double rate_coefficient = 0.0;      // lambda_e [s^-1 (m/s)^-a_e]
  double velocity_exponent = 0.0, stress_exponent = 0.0, reference_stress_Pa = 0.0;
  double residual_fines_content = 0.0;
  double fines_dispersion_m2_s = 0.0;
  double dispersivity_m = 0.0;

  // Time.
  double duration_s = 0.0;
  double initial_step_s = 0.0, min_step_s = 0.0, max_step_s = 0.0;
  std::int64_t max_steps = 0;          // the run fails past this many steps (rows)
  std::vector<double> output_times_s;  // fields written at these times
  double watch_radius_m = 0.0;         // the watched nodes' f_c: mean within this distance
  struct WatchedPoint {
    std::string name;  // of its series: settlement_<name>, ...
    double x_m, y_m;   // where it is (the nearest node reports)
  };
  std::vector<WatchedPoint> watched;   // the crest, slope crest, slope toe and seepage point by default

  std::int64_t checkpoint_steps = 0;  // commit the run file every this many steps
  std::string run_file;
  std::string scene_toml;
};

namespace config {
const SceneSchema& fem_schema();
}

FemScene make_fem_scene(const config::SceneTable& table);

// The scene's soil laws as the predictor has them: the permeability (Eq 7.10 or 6.16) and the
// residual-fines erosion law (Eq 7.42), for fem_ref's material and the dam model alike.
PermeabilityParams scene_permeability(const FemScene& scene);
ResidualFinesErosionParams scene_erosion_law(const FemScene& scene);

}  // namespace suffusion
