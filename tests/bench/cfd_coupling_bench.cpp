// Cost of the CFD-DEM coupling over the DEM alone on the same sample (issue target: overhead
// <= 25 %), for both fluid models: a gap-graded RVE is prepared (thesis §3.2.2, gravity on),
// then the same number of DEM steps is timed with the fluid forces held (computed once) and
// with the fluid model advanced every N steps (the suffusion test's loop at i = 1, its sieve
// too fine to pass a grain, so that every run moves the same grains). First, on the prepared
// sample held still: the seepage model's one steady solve against the Navier-Stokes model
// marched (fluid steps of 100 DEM steps) until its flow is within 1 % of its own steady flow.
//
// Run:   build/release/tests/cfd_coupling_bench [COARSE_GRAINS] [FINE_DIAMETER_MM] [TIME_STEP_S] [STEPS]
//        (defaults 40 0.6 1e-6 20000)
// Prints the wall times, and per DEM step without and with coupling every 25, 50, 100, 200 steps.
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>

#include "suffusion/cfd/navier_stokes.hpp"
#include "suffusion/dem/cuboid_sample.hpp"
#include "suffusion/dem/grain_dispersal.hpp"
#include "suffusion/dem/sample_preparation.hpp"
#include "suffusion/dem/seepage_erosion.hpp"

using namespace suffusion;
using namespace suffusion::dem;

int main(int argc, char** argv) {
  Grading grading;
  grading.coarse_grains = argc > 1 ? std::strtoul(argv[1], nullptr, 10) : 40;
  grading.fine_diameter_min_m = (argc > 2 ? std::atof(argv[2]) : 0.6) * 1e-3;
  grading.fine_diameter_max_m = 1.1 * grading.fine_diameter_min_m;
  DemSettings settings;
  settings.time_step_s = argc > 3 ? std::atof(argv[3]) : 1e-6;
  const long steps = argc > 4 ? std::atol(argv[4]) : 20000;

  DispersedSample sample = disperse_grains(grading, 0.17, 80.0 / 15.0, 1);
  Material wall;
  wall.young_modulus_Pa = 1e10;
  wall.friction = 0.0;
  DemSystem prepared(std::move(sample.particles), cuboid_walls(sample.lower_m, sample.upper_m), Material{}, wall,
                     settings);
  prepare_sample(prepared, PreparationSettings{});
  std::printf("%zu grains prepared at t = %.4f s\n", prepared.particles().size(), prepared.time_s());
  const auto now = [] { return std::chrono::steady_clock::now(); };
  const auto since = [](auto start) { return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count(); };

  {
    // The steady field on the still sample, i = 1.
    const Eigen::Vector3d lower = cuboid_lower_m(prepared.walls()), size = cuboid_size_m(prepared.walls());
    const cfd::FluidGrid grid = cfd::FluidGrid::covering(lower, lower + size, 2e-3);
    cfd::SeepageSettings seepage;
    seepage.inlet_pressure_Pa = 998.0 * 9.81 * size.z();
    auto start = now();
    // Still: the rattlers' velocities (up to 0.1 m/s here) would otherwise drag the fluid for ever.
    dem::Particles still = prepared.particles();
    for (Eigen::Vector3d& v : still.velocity_m_s) v.setZero();
    const cfd::FlowField steady = cfd::solve_seepage(grid, still, seepage);
    const double seepage_s = since(start);
    cfd::NavierStokesSettings ns;
    ns.inlet_pressure_Pa = seepage.inlet_pressure_Pa;
    cfd::NavierStokesFlow flow(grid, ns);
    const double dt = 100.0 * settings.time_step_s;
    std::vector<double> history;
    start = now();
    for (int step = 0; step < 100000; ++step) {
      history.push_back(flow.advance(grid, still, dt).flow_rate_m3_s);
      if (step > 10 && std::fabs(history[static_cast<std::size_t>(step)] - history[static_cast<std::size_t>(step) - 10]) <
                           1e-9 * std::fabs(history.back())) {
        break;
      }
    }
    const double marched_s = since(start), per_step = marched_s / static_cast<double>(history.size());
    std::size_t within = 0;
    while (std::fabs(history[within] / history.back() - 1.0) > 0.01) ++within;
    std::printf("still sample, %d x %d x %d cells, i = 1: seepage steady solve %.3g ms (%d Picard iterations)\n",
                grid.cells.x(), grid.cells.y(), grid.cells.z(), 1e3 * seepage_s, steady.iterations);
    std::printf("Navier-Stokes: %.3g ms per fluid step of %.3g s; within 1 %% of its steady flow after %zu steps "
                "(%.3g s of flow, %.3g ms); its steady flow / seepage's = %.4f\n",
                1e3 * per_step, dt, within + 1, dt * static_cast<double>(within + 1),
                1e3 * per_step * static_cast<double>(within + 1), history.back() / steady.flow_rate_m3_s);
  }

  // The baseline is the DEM alone under the same loads: the fluid forces computed once and
  // held (without them the fines fall through the pores instead of rising, and the list is
  // rebuilt far more often, which is not the coupling's cost).
  // Of the last run, per fluid step: Picard iterations or sub-steps, and wall time.
  double mean_iterations = 0.0, fluid_ms_per_call = 0.0, last_fluid_wall_s = 0.0;
  const auto seconds_per_step = [&](long fluid_every, FluidModel model) {
    DemSystem system = prepared;
    ErosionSettings e;
    e.fluid_model = model;
    e.gradient = [](double) { return 1.0; };
    // Openings too small for any grain: the same grains in every run, none eroded.
    e.sieve_opening_m = 0.5 * grading.fine_diameter_min_m;
    e.sieve_pitch_m = 2.0 * e.sieve_opening_m;
    e.dem_steps_per_fluid_step = fluid_every;
    e.output_interval = 1;
    e.duration_s = static_cast<double>(steps) * settings.time_step_s;
    double iterations = 0.0, calls = 0.0;
    const auto start = now();
    run_seepage_erosion(system, e, erosion_reference(system), [&](const ErosionState& state) {
      iterations += state.fluid_iterations;
      last_fluid_wall_s = state.fluid_wall_s;
      calls += 1.0;
    });
    mean_iterations = iterations / calls;
    fluid_ms_per_call = 1e3 * last_fluid_wall_s / calls;
    return since(start) / static_cast<double>(steps);
  };
  seconds_per_step(steps, FluidModel::seepage);  // warm-up: the first run pays for first touches of memory
  const double alone = seconds_per_step(steps, FluidModel::seepage);
  std::printf("DEM alone (fluid forces held): %.3g s per step\n", alone);
  for (const long every : {25L, 50L, 100L, 200L}) {
    const double seepage = seconds_per_step(every, FluidModel::seepage);
    const double picard = mean_iterations, seepage_ms = fluid_ms_per_call;
    const double navier_stokes = seconds_per_step(every, FluidModel::navier_stokes);
    std::printf("fluid every %3ld steps: seepage %.3g s per step (overhead %.1f %%; %.3g ms and %.1f Picard iterations "
                "per fluid step), Navier-Stokes %.3g s (%.1f %%; %.3g ms, %.1f sub-steps)\n",
                every, seepage, 100.0 * (seepage / alone - 1.0), seepage_ms, picard, navier_stokes,
                100.0 * (navier_stokes / alone - 1.0), fluid_ms_per_call, mean_iterations);
  }
}
