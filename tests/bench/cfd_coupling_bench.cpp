// Cost of the CFD-DEM coupling over the DEM alone on the same sample (issue target: overhead
// <= 25 %): a gap-graded RVE is prepared (thesis §3.2.2, gravity on), then the same number of
// DEM steps is timed without fluid and with the seepage model solved every N steps (the
// suffusion test's loop at i = 1, the sieve on top).
//
// Run:   build/release/tests/cfd_coupling_bench [COARSE_GRAINS] [FINE_DIAMETER_MM] [TIME_STEP_S] [STEPS]
//        (defaults 40 0.6 1e-6 20000)
// Prints the wall time per DEM step without and with coupling every 25, 50, 100 steps.
#include <chrono>
#include <cstdio>
#include <cstdlib>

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

  const auto seconds_per_step = [&](long fluid_every) {
    DemSystem system = prepared;
    ErosionSettings e;
    e.gradient = GradientSchedule::constant(1.0);
    e.sieve_opening_m = 2.5 * grading.fine_diameter_max_m;
    e.sieve_pitch_m = e.sieve_opening_m + grading.fine_diameter_max_m;
    e.dem_steps_per_fluid_step = fluid_every > 0 ? fluid_every : steps;
    e.output_interval = 1000000;
    e.duration_s = static_cast<double>(steps) * settings.time_step_s;
    const auto start = std::chrono::steady_clock::now();
    if (fluid_every > 0) {
      run_seepage_erosion(system, e, erosion_reference(system));
    } else {
      CuboidSample walls(system.walls());
      walls.servo({50e3, 50e3, 50e3}, Eigen::Matrix<bool, 3, 1>::Constant(true), 0.05);
      walls.wall(Face::z_upper).sieve = SieveOpenings{e.sieve_opening_m, e.sieve_pitch_m};
      for (long s = 0; s < steps; ++s) {
        system.step();
        walls.update_servos(settings.time_step_s);
      }
    }
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count() / static_cast<double>(steps);
  };
  const double alone = seconds_per_step(0);
  std::printf("DEM alone: %.3g s per step\n", alone);
  for (const long every : {25L, 50L, 100L}) {
    const double coupled = seconds_per_step(every);
    std::printf("seepage every %3ld steps: %.3g s per step, overhead %.1f %%\n", every, coupled,
                100.0 * (coupled / alone - 1.0));
  }
}
