// The suffusion test of the RVE (thesis §3.2.2, step 3): the top wall becomes a sieve whose
// square openings pass the fines and hold the coarse grains (thesis: 2.5 times the largest
// fine, below the coarse size), the six walls keep the stresses of the prepared sample, and
// water flows upward through it (against gravity, as in the thesis) under a hydraulic-gradient
// path i(t) that the caller gives (the run driver adapts the scene's schedule). Grains that
// come out through the sieve are eroded.
//
// Coupling: every `dem_steps_per_fluid_step` DEM steps the fluid model solves the flow through
// the current sample, on a grid of cells of about `fluid_cell_m` fitted between the walls (its
// cell count fixed at the start, the cells following the servoed walls), with the excess
// pore-pressure drop i rho_f g H over its height H; each grain then carries, until the next fluid
// step, its drag, the pressure-gradient force of that excess pressure and the buoyancy of the
// hydrostatic one (thesis Eqs 2.6-2.8). The models: the steady seepage flow of each fluid step
// (cfd/seepage.hpp, Picard started from the last step's field), or the volume-averaged
// Navier-Stokes flow advanced by one fluid step (cfd/navier_stokes.hpp, the walls' own slow
// motion neglected). The fluid's time scale is long against the DEM's: the thesis' fluid step
// is 100 of its DEM steps. A resumed run restarts a Navier-Stokes fluid at rest: it regains its
// flow within the drag time rho_f alpha_f / beta, about a millisecond.
#pragma once

#include <functional>

#include "suffusion/cfd/seepage.hpp"
#include "suffusion/dem/system.hpp"

namespace suffusion::dem {

enum class FluidModel { seepage, navier_stokes };

// The hydraulic gradient i [-], positive upward, against the time since the test's start [s].
using HydraulicGradientPath = std::function<double(double time_s)>;

struct ErosionSettings {
  FluidModel fluid_model = FluidModel::seepage;
  cfd::DragLaw drag = cfd::DragLaw::gidaspow_lu;
  cfd::Fluid fluid;
  HydraulicGradientPath gradient;        // required
  double duration_s = 14.0;              // thesis §3.2.2
  double gravity_m_s2 = 9.81;            // along -z; sets rho_f g of the head and the buoyancy
  double fluid_cell_m = 2e-3;            // thesis: the largest grain
  int void_fraction_smoothing = 0;       // passes (cfd/fluid_grid.hpp)
  long dem_steps_per_fluid_step = 100;   // thesis Table 3.2: 2e-5 s over 2e-7 s
  double sieve_opening_m = 0.825e-3;     // 2.5 x 0.33 mm
  double sieve_pitch_m = 1.155e-3;       // opening + bars of the largest fine's diameter
  double axial_stress_Pa = 50e3;
  double radial_stress_Pa = 50e3;
  double servo_max_speed_m_s = 0.05;
  double surface_layer_m = 2e-3;         // fines this far below the sieve make the surface velocity
  long output_interval = 10;             // fluid steps between observations
};

// What the test measures from: the sample at its start.
struct ErosionReference {
  double start_time_s = 0.0;
  double fines_mass_kg = 0.0;            // of the sample at the start
  double solids_mass_kg = 0.0;
  std::size_t passed_before = 0;         // grains passed (and removed) before the test
};
ErosionReference erosion_reference(const DemSystem& system);

struct ErosionState {
  double time_s = 0.0;                   // since the start of the test
  double gradient = 0.0;                 // i
  double mass_loss_ratio = 0.0;          // eroded fines mass / initial fines mass
  double eroded_fines = 0.0;             // count
  double superficial_velocity_m_s = 0.0; // q / A at the outlet
  double permeability_m_s = 0.0;         // k = q / (A i), thesis Eq 4.4 (NaN at i = 0)
  double surface_velocity_m_s = 0.0;     // mean v_z of the fines within surface_layer of the sieve
  double mean_fines_drag_N = 0.0;        // mean |f_d + f_grad p| on the fines, buoyancy excluded
  std::size_t clamped_cells = 0;
  std::size_t empty_cells = 0;
  int fluid_iterations = 0;              // of the last fluid step: Picard iterations or sub-steps
  double fluid_wall_s = 0.0;             // wall time in the fluid model (and its forces) so far
};

// Runs from the current state to duration_s (resumable at an observation: pass the
// reference of the start); `observe` is called at the start and every output_interval fluid
// steps. Returns the last state.
ErosionState run_seepage_erosion(DemSystem& system, const ErosionSettings& settings, const ErosionReference& reference,
                                 const std::function<void(const ErosionState&)>& observe = {});

}  // namespace suffusion::dem
