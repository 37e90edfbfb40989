#include "suffusion/dem/triaxial_test.hpp"

#include <stdexcept>

#include "suffusion/dem/cuboid_sample.hpp"
#include "suffusion/dem/sample_preparation.hpp"

namespace suffusion::dem {

TriaxialReference triaxial_reference(const DemSystem& system) {
  const Eigen::Vector3d size = cuboid_size_m(system.walls());
  return {size.z(), size.prod(), system.time_s()};
}

TriaxialState triaxial_state(const DemSystem& system, const TriaxialReference& reference) {
  const Eigen::Vector3d size = cuboid_size_m(system.walls());
  const Eigen::Vector3d stress = cuboid_stress_Pa(system.walls());
  TriaxialState s;
  s.time_s = system.time_s() - reference.start_time_s;
  s.axial_strain = (reference.initial_height_m - size.z()) / reference.initial_height_m;
  s.volumetric_strain = (reference.initial_volume_m3 - size.prod()) / reference.initial_volume_m3;
  s.axial_stress_Pa = stress.z();
  s.radial_stress_Pa = 0.5 * (stress.x() + stress.y());
  s.mean_stress_Pa = (s.axial_stress_Pa + 2.0 * s.radial_stress_Pa) / 3.0;
  s.deviatoric_stress_Pa = s.axial_stress_Pa - s.radial_stress_Pa;
  s.void_ratio = cuboid_void_ratio(system);
  return s;
}

TriaxialState run_triaxial_test(DemSystem& system, const TriaxialSettings& settings, const TriaxialReference& reference,
                                const std::function<void(const TriaxialState&)>& observe) {
  if (!(settings.axial_strain_rate_1_s > 0.0) || !(settings.final_axial_strain > 0.0 && settings.final_axial_strain < 1.0) ||
      settings.output_interval < 1) {
    throw std::invalid_argument("triaxial test: need strain rate > 0, 0 < final axial strain < 1, output interval >= 1");
  }
  CuboidSample sample(system.walls());
  sample.servo({settings.radial_stress_Pa, settings.radial_stress_Pa, 0.0}, {true, true, false},
               settings.servo_max_speed_m_s);
  sample.update_servos(system.time_step_s());
  sample.wall(Face::z_upper).velocity_m_s =
      Eigen::Vector3d(0.0, 0.0, -settings.axial_strain_rate_1_s * reference.initial_height_m);
  TriaxialState state = triaxial_state(system, reference);
  if (observe) observe(state);
  while (state.axial_strain < settings.final_axial_strain) {
    for (long s = 0; s < settings.output_interval; ++s) {
      system.step();
      sample.update_servos(system.time_step_s());
    }
    state = triaxial_state(system, reference);
    if (observe) observe(state);
  }
  return state;
}

}  // namespace suffusion::dem
