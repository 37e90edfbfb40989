// Cost of the CFD-DEM coupling over the DEM alone on the same sample (issue target: overhead
// <= 25 %): a gap-graded RVE is prepared (thesis §3.2.2, gravity on), then the same number of
// DEM steps is timed with the fluid forces held (computed once) and with the seepage model
// solved every N steps (the suffusion test's loop at i = 1, its sieve too fine to pass a
// grain, so that every run moves the same grains).
//
// Run:   build/release/tests/cfd_coupling_bench [COARSE_GRAINS] [FINE_DIAMETER_MM] [TIME_STEP_S] [STEPS]
//        (defaults 40 0.6 1e-6 20000)
// Prints the wall time per DEM step without and with coupling every 25, 50, 100, 200 steps.
#include <chrono>
#include <cstdio>
#include <cstdlib>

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

  // The baseline is the DEM alone under the same loads: the fluid forces computed once and
  // held (without them the fines fall through the pores instead of rising, and the list is
  // rebuilt far more often, which is not the coupling's cost).
  const auto seconds_per_step = [&](long fluid_every) {
    DemSystem system = prepared;
    ErosionSettings e;
    e.gradient = GradientSchedule::constant(1.0);
    // Openings too small for any grain: the same grains in every run, none eroded.
    e.sieve_opening_m = 0.5 * grading.fine_diameter_min_m;
    e.sieve_pitch_m = 2.0 * e.sieve_opening_m;
    e.dem_steps_per_fluid_step = fluid_every;
    e.output_interval = 1000000;
    e.duration_s = static_cast<double>(steps) * settings.time_step_s;
    const auto start = std::chrono::steady_clock::now();
    run_seepage_erosion(system, e, erosion_reference(system));
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count() / static_cast<double>(steps);
  };
  seconds_per_step(steps);  // warm-up: the first run pays for first touches of memory
  const double alone = seconds_per_step(steps);
  std::printf("DEM alone (fluid forces held): %.3g s per step\n", alone);
  for (const long every : {25L, 50L, 100L, 200L}) {
    const double coupled = seconds_per_step(every);
    std::printf("seepage every %3ld steps: %.3g s per step, overhead %.1f %%\n", every, coupled,
                100.0 * (coupled / alone - 1.0));
  }
}
