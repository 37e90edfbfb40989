// Strain-controlled drained triaxial compression of a prepared sample (the test that
// calibrates the critical-state model, thesis §6.2): the bottom wall still, the top wall
// moving down at the constant speed eps_rate H_0 (engineering axial strain rate), the four
// lateral walls servoed to sigma_r. "Drained": dry grains, the volume changes freely.
// Compression positive: eps_a = (H_0 - H) / H_0, eps_v = (V_0 - V) / V_0, sigma from the wall
// forces (cuboid_sample.hpp), sigma_r the mean of x and y, p' = (sigma_a + 2 sigma_r) / 3,
// q = sigma_a - sigma_r.
#pragma once

#include <functional>

#include "suffusion/dem/system.hpp"

namespace suffusion::dem {

struct TriaxialSettings {
  double radial_stress_Pa = 50e3;
  double axial_strain_rate_1_s = 0.5;  // quasi-static while eps_rate d sqrt(rho / p') << 1
  double final_axial_strain = 0.2;
  double servo_max_speed_m_s = 0.05;
  long output_interval = 1000;         // steps between observations
};

struct TriaxialState {
  double time_s = 0.0;                 // since the start of the test
  double axial_strain = 0.0;
  double volumetric_strain = 0.0;
  double axial_stress_Pa = 0.0;
  double radial_stress_Pa = 0.0;
  double mean_stress_Pa = 0.0;         // p'
  double deviatoric_stress_Pa = 0.0;   // q
  double void_ratio = 0.0;
};

// What the strains are measured from: the sample at the start of the test.
struct TriaxialReference {
  double initial_height_m = 0.0;
  double initial_volume_m3 = 0.0;
  double start_time_s = 0.0;
};
TriaxialReference triaxial_reference(const DemSystem& system);

TriaxialState triaxial_state(const DemSystem& system, const TriaxialReference& reference);

// Runs from the current state to the final axial strain; `observe` is called now and every
// output_interval steps. A test restarted from a checkpoint taken at an observation passes the
// reference of its start. Returns the last state.
TriaxialState run_triaxial_test(DemSystem& system, const TriaxialSettings& settings, const TriaxialReference& reference,
                                const std::function<void(const TriaxialState&)>& observe = {});

}  // namespace suffusion::dem
