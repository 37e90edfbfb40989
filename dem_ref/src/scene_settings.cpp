#include "suffusion/dem/scene_settings.hpp"

#include "suffusion/dem/cuboid_sample.hpp"
#include "suffusion/dem/grain_dispersal.hpp"
#include "suffusion/dem/scene_input_error.hpp"

namespace suffusion::dem {

namespace {

cfd::DragLaw drag_law(const std::string& name) {
  for (const cfd::DragLaw law : {cfd::DragLaw::ergun, cfd::DragLaw::wen_yu, cfd::DragLaw::gidaspow_lu,
                                 cfd::DragLaw::di_felice}) {
    if (name == cfd::drag_law_name(law)) return law;
  }
  throw SceneInputError("unknown drag law '" + name + "'");
}

}  // namespace

Material grain_material(const DemScene& s) {
  return {s.young_modulus_Pa, s.poisson_ratio, s.friction, s.restitution, s.rolling_friction};
}

Material wall_material(const DemScene& s) {
  return {s.wall_young_modulus_Pa, s.wall_poisson_ratio, s.wall_friction, s.restitution, 0.0};
}

PreparationSettings preparation_settings(const DemScene& s) {
  PreparationSettings p;
  p.precompression_stress_Pa = s.precompression_stress_Pa;
  p.axial_stress_Pa = s.axial_stress_Pa;
  p.radial_stress_Pa = s.radial_stress_Pa;
  p.isotropic_stress_Pa = s.isotropic_stress_Pa;
  p.gravity_m_s2 = s.gravity_m_s2;
  p.gravity_balance_min_time_s = s.gravity_balance_min_time_s;
  p.gravity_balance_settling_window_s = s.settling_window_s;
  p.criteria.settling_tolerance = s.settling_tolerance;
  p.servo_max_speed_m_s = s.servo_max_speed_m_s;
  p.grain_friction = s.preparation_friction;
  p.criteria.stress_tolerance = s.stress_tolerance;
  p.criteria.unbalanced_force_ratio = s.unbalanced_force_ratio;
  p.criteria.kinetic_energy_ratio = s.kinetic_energy_ratio;
  p.criteria.max_time_s = s.stage_max_time_s;
  p.criteria.check_interval = s.check_interval;
  return p;
}

TriaxialSettings triaxial_settings(const DemScene& s) {
  TriaxialSettings t;
  t.radial_stress_Pa = s.radial_stress_Pa;
  t.axial_strain_rate_1_s = s.axial_strain_rate_1_s;
  t.final_axial_strain = s.final_axial_strain;
  t.servo_max_speed_m_s = s.triaxial_servo_max_speed_m_s;
  t.output_interval = s.output_interval;
  return t;
}

ErosionSettings erosion_settings(const DemScene& s) {
  ErosionSettings e;
  e.fluid_model = s.fluid_model == "navier_stokes" ? FluidModel::navier_stokes : FluidModel::seepage;
  e.drag = drag_law(s.drag_law);
  e.fluid = {s.fluid_density_kg_m3, s.fluid_viscosity_Pa_s};
  e.duration_s = s.erosion_duration_s;
  e.gravity_m_s2 = s.gravity_m_s2;
  e.fluid_cell_m = s.fluid_cell_m;
  e.void_fraction_smoothing = static_cast<int>(s.void_fraction_smoothing);
  e.dem_steps_per_fluid_step = s.dem_steps_per_fluid_step;
  e.sieve_opening_m = s.sieve_opening_m;
  e.sieve_pitch_m = s.sieve_pitch_m;
  e.axial_stress_Pa = s.axial_stress_Pa;
  e.radial_stress_Pa = s.radial_stress_Pa;
  e.servo_max_speed_m_s = s.triaxial_servo_max_speed_m_s;
  e.surface_layer_m = s.surface_layer_m;
  e.output_interval = s.output_interval;
  return e;
}

DemSystem initial_system(const DemScene& s) {
  Grading g;
  g.coarse_diameter_min_m = s.coarse_diameter_min_m;
  g.coarse_diameter_max_m = s.coarse_diameter_max_m;
  g.fine_diameter_min_m = s.fine_diameter_min_m;
  g.fine_diameter_max_m = s.fine_diameter_max_m;
  g.fines_content = s.fines_content;
  g.density_kg_m3 = s.density_kg_m3;
  g.coarse_grains = static_cast<std::size_t>(s.coarse_grains);
  DispersedSample sample =
      disperse_grains(g, s.initial_solid_fraction, s.initial_height_to_width, static_cast<std::uint64_t>(s.seed));
  DemSettings settings;
  settings.time_step_s = s.time_step_s;
  settings.threads = static_cast<int>(s.threads);
  settings.rayleigh_fraction = s.rayleigh_fraction;
  try {
    return DemSystem(std::move(sample.particles), cuboid_walls(sample.lower_m, sample.upper_m), grain_material(s),
                     wall_material(s), settings);
  } catch (const UnstableTimeStep& error) {
    throw SceneInputError("scene " + s.name + ": " + error.what() + " (key time.step)");
  }
}

}  // namespace suffusion::dem
