// Wall time of the erosion law's calibration (training/erosion_calibration.hpp) on the 11 cases
// of the thesis Table 6.2 design (synthetic runs, tests/support/synthetic_erosion.hpp: 34 points
// a case, noise 0.002), fitted from far off as `suffusion train fit` does: the staged and the
// joint fit (target: <= 10 s for 11 cases), the bootstrap of 200 resamples over scenes, and the
// leave-one-scene-out cross-validation (11 full fits).
//
// Run: build/release/tests/erosion_fit_bench   (build the release preset first)
#include <benchmark/benchmark.h>

#include "suffusion/training/erosion_calibration.hpp"
#include "synthetic_erosion.hpp"

namespace {

using namespace suffusion;
using namespace suffusion::training;

const std::vector<ErosionCase>& cases() {
  static const std::vector<ErosionCase> c = testing::synthetic_erosion_cases(thesis_table_6_3_cfd_dem(), 0.002, 1);
  return c;
}

void fit(benchmark::State& state, ErosionFitMethod method) {
  const ThesisErosionParams start = testing::far_start(thesis_table_6_3_cfd_dem());
  for (auto _ : state) benchmark::DoNotOptimize(calibrate_erosion_law(cases(), method, start).rms_residual);
}
BENCHMARK_CAPTURE(fit, staged, ErosionFitMethod::staged)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(fit, joint, ErosionFitMethod::joint)->Unit(benchmark::kMillisecond);

void bootstrap_200(benchmark::State& state) {
  const ErosionCalibration full =
      calibrate_erosion_law(cases(), ErosionFitMethod::staged, testing::far_start(thesis_table_6_3_cfd_dem()));
  for (auto _ : state) benchmark::DoNotOptimize(bootstrap_erosion_law(cases(), ErosionFitMethod::staged, full, 200, 1).resamples);
}
BENCHMARK(bootstrap_200)->Unit(benchmark::kMillisecond);

void leave_one_scene_out_11(benchmark::State& state) {
  const ThesisErosionParams start = testing::far_start(thesis_table_6_3_cfd_dem());
  for (auto _ : state) benchmark::DoNotOptimize(leave_one_scene_out(cases(), ErosionFitMethod::staged, start).size());
}
BENCHMARK(leave_one_scene_out_11)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
