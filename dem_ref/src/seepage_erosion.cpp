#include "suffusion/dem/seepage_erosion.hpp"

#include <chrono>
#include <cmath>
#include <numbers>
#include <optional>
#include <stdexcept>

#include "suffusion/cfd/navier_stokes.hpp"
#include "suffusion/dem/cuboid_sample.hpp"

namespace suffusion::dem {

namespace {

using std::numbers::pi;

double fines_mass_kg(const Particles& p) {
  double mass = 0.0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    if (p.grain[i] == Grain::fine) mass += p.mass_kg[i];
  }
  return mass;
}

double eroded_fines_mass_kg(const DemSystem& system, const ErosionReference& reference, std::size_t& count) {
  double mass = 0.0;
  count = 0;
  const std::vector<PassedGrain>& passed = system.passed();
  for (std::size_t k = reference.passed_before; k < passed.size(); ++k) {
    if (passed[k].grain == static_cast<int>(Grain::fine)) {
      mass += passed[k].mass_kg;
      ++count;
    }
  }
  return mass;
}

// The fluid model of the test and its grid.
class FluidCoupling {
 public:
  FluidCoupling(const DemSystem& system, const ErosionSettings& s) : settings_(s) {
    const std::vector<PlaneWall>& walls = system.walls();
    const Eigen::Vector3d lower = cuboid_lower_m(walls);
    cells_ = cfd::FluidGrid::covering(lower, lower + cuboid_size_m(walls), s.fluid_cell_m).cells;
    if (s.fluid_model == FluidModel::navier_stokes) {
      cfd::NavierStokesSettings ns;
      ns.drag = s.drag;
      ns.fluid = s.fluid;
      ns.smoothing_passes = s.void_fraction_smoothing;
      navier_stokes_.emplace(grid(walls), ns);
    }
  }

  // The fluid's forces for the next fluid step (after `dt_s` of DEM steps); fills the flow
  // measures of `state`.
  void apply(DemSystem& system, double gradient, double dt_s, ErosionState& state) {
    const auto start = std::chrono::steady_clock::now();
    const ErosionSettings& s = settings_;
    const cfd::FluidGrid fluid_grid = grid(system.walls());
    const Eigen::Vector3d size = cuboid_size_m(system.walls());
    const double unit_weight = s.fluid.density_kg_m3 * s.gravity_m_s2;
    const double inlet_Pa = gradient * unit_weight * size.z();  // excess pore pressure, outlet 0
    Particles& p = system.particles();
    if (navier_stokes_) {
      navier_stokes_->set_pressures(inlet_Pa, 0.0);
      field_ = navier_stokes_->advance(fluid_grid, p, dt_s);
    } else {
      cfd::SeepageSettings seepage;
      seepage.drag = s.drag;
      seepage.fluid = s.fluid;
      seepage.smoothing_passes = s.void_fraction_smoothing;
      seepage.inlet_pressure_Pa = inlet_Pa;
      // The flux to 1e-6: far below the change of the fluid forces between two fluid steps, and
      // 4 to 6 Picard iterations from the last step's field instead of 15 for 1e-10.
      seepage.tolerance = 1e-6;
      field_ = cfd::solve_seepage(fluid_grid, p, seepage, field_.velocity_m_s.empty() ? nullptr : &field_);
    }
    const std::vector<Eigen::Vector3d> forces = cfd::fluid_forces_N(fluid_grid, p, s.drag, s.fluid, field_);
    double fines = 0.0, drag = 0.0;
    for (std::size_t i = 0; i < p.size(); ++i) {
      const double volume = 4.0 / 3.0 * pi * std::pow(p.radius_m[i], 3);
      p.external_force_N[i] = forces[i] + Eigen::Vector3d(0.0, 0.0, unit_weight * volume);  // + buoyancy
      if (p.grain[i] == Grain::fine) {
        fines += 1.0;
        drag += forces[i].norm();
      }
    }
    state.gradient = gradient;
    state.superficial_velocity_m_s = field_.flow_rate_m3_s / (size.x() * size.y());
    state.permeability_m_s = gradient > 0.0 ? state.superficial_velocity_m_s / gradient : NAN;
    state.mean_fines_drag_N = fines > 0.0 ? drag / fines : 0.0;
    state.clamped_cells = field_.clamped_cells;
    state.empty_cells = field_.empty_cells;
    state.fluid_iterations = field_.iterations;
    state.fluid_wall_s += std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  }

 private:
  cfd::FluidGrid grid(const std::vector<PlaneWall>& walls) const {
    const Eigen::Vector3d lower = cuboid_lower_m(walls);
    return cfd::FluidGrid::covering(lower, lower + cuboid_size_m(walls), cells_);
  }

  ErosionSettings settings_;
  Eigen::Vector3i cells_;
  std::optional<cfd::NavierStokesFlow> navier_stokes_;
  cfd::FlowField field_;
};

void measure(const DemSystem& system, const ErosionSettings& s, const ErosionReference& reference,
             ErosionState& state) {
  const Particles& p = system.particles();
  std::size_t count = 0;
  state.time_s = system.time_s() - reference.start_time_s;
  state.mass_loss_ratio = eroded_fines_mass_kg(system, reference, count) / reference.fines_mass_kg;
  state.eroded_fines = static_cast<double>(count);
  const double top = system.walls()[static_cast<std::size_t>(Face::z_upper)].point_m.z();
  double near = 0.0, speed = 0.0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    if (p.grain[i] == Grain::fine && p.position_m[i].z() >= top - s.surface_layer_m) {
      near += 1.0;
      speed += p.velocity_m_s[i].z();
    }
  }
  state.surface_velocity_m_s = near > 0.0 ? speed / near : 0.0;
}

}  // namespace

ErosionReference erosion_reference(const DemSystem& system) {
  double solids = 0.0;
  for (const double m : system.particles().mass_kg) solids += m;
  return {system.time_s(), fines_mass_kg(system.particles()), solids, system.passed().size()};
}

ErosionState run_seepage_erosion(DemSystem& system, const ErosionSettings& s, const ErosionReference& reference,
                                 const std::function<void(const ErosionState&)>& observe) {
  if (!(s.duration_s > 0.0) || s.dem_steps_per_fluid_step < 1 || s.output_interval < 1 || !(s.fluid_cell_m > 0.0) ||
      !(s.sieve_opening_m > 0.0 && s.sieve_pitch_m > s.sieve_opening_m)) {
    throw std::invalid_argument(
        "seepage erosion: need duration > 0, DEM steps per fluid step >= 1, output interval >= 1, fluid cell > 0 "
        "and sieve pitch > opening > 0");
  }
  if (!s.gradient) throw std::invalid_argument("seepage erosion: no hydraulic-gradient path i(t) given");
  if (!(reference.fines_mass_kg > 0.0)) throw std::invalid_argument("seepage erosion: the sample holds no fines");
  system.set_gravity({0.0, 0.0, -s.gravity_m_s2});
  CuboidSample sample(system.walls());
  sample.servo({s.radial_stress_Pa, s.radial_stress_Pa, s.axial_stress_Pa}, Eigen::Matrix<bool, 3, 1>::Constant(true),
               s.servo_max_speed_m_s);
  sample.update_servos(system.time_step_s());
  sample.wall(Face::z_upper).sieve = SieveOpenings{s.sieve_opening_m, s.sieve_pitch_m};

  ErosionState state;
  const auto elapsed = [&] { return system.time_s() - reference.start_time_s; };
  long fluid_steps = 0;
  const double fluid_step_s = static_cast<double>(s.dem_steps_per_fluid_step) * system.time_step_s();
  FluidCoupling fluid(system, s);
  fluid.apply(system, s.gradient(elapsed()), fluid_step_s, state);
  measure(system, s, reference, state);
  if (observe) observe(state);
  while (elapsed() < s.duration_s) {
    for (long k = 0; k < s.dem_steps_per_fluid_step; ++k) {
      system.step();
      sample.update_servos(system.time_step_s());
    }
    ++fluid_steps;
    const bool output = fluid_steps % s.output_interval == 0 || elapsed() >= s.duration_s;
    fluid.apply(system, s.gradient(elapsed()), fluid_step_s, state);
    if (output) {
      measure(system, s, reference, state);
      if (observe) observe(state);
    }
  }
  return state;
}

}  // namespace suffusion::dem
