// Predictor speed, as monitoring software sees it: one sensor update (suffusion_step, one
// minute of the laboratory schedule), one full forecast (the GS-C-5 schedule over 5 h with
// 1-min outputs), and the memory of a handle.
//
// Run: build/release/tests/predictor_bench   (build the release preset first)
#include <benchmark/benchmark.h>

#include <cstdio>
#include <vector>

#include "suffusion/predictor.h"
#include "suffusion/predictor/gradient_schedule.hpp"

namespace {

suffusion_predictor* make_handle(double q_Pa) {
  suffusion_params params;
  suffusion_default_params(&params);
  params.deviatoric_stress_Pa = q_Pa;
  suffusion_predictor* p = nullptr;
  suffusion_create(&params, nullptr, &p, nullptr, 0);
  return p;
}

// Sensor updates one minute apart through the whole GS-C-5 test (300 readings on the Chang &
// Zhang schedule, a fresh handle each iteration, so every step does real work: the sample
// erodes and never fails). ns_per_step = iteration time / 300; the create/destroy pair in
// each iteration costs about 0.1 % of it.
void step_through_gs_c_5(benchmark::State& state, double q_swing_Pa) {
  const auto schedule = suffusion::GradientSchedule::chang_zhang(600.0, 120.0, 18000.0);
  std::vector<suffusion_reading> readings;
  for (int minute = 1; minute <= 300; ++minute) {
    const double q = 100e3 + q_swing_Pa * (minute % 2);
    readings.push_back({60.0 * minute, schedule.at(60.0 * minute), 50e3, q});
  }
  suffusion_output out;
  for (auto _ : state) {
    suffusion_predictor* p = make_handle(100e3);
    for (const suffusion_reading& r : readings) benchmark::DoNotOptimize(suffusion_step(p, &r, &out));
    suffusion_destroy(p);
  }
  if (out.flags & SUFFUSION_FLAG_FAILED) state.SkipWithError("the sample failed: not a representative step");
  state.counters["ns_per_step"] = benchmark::Counter(
      static_cast<double>(readings.size()) * static_cast<double>(state.iterations()) * 1e-9,
      benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
}

void BM_StepOneMinute(benchmark::State& state) { step_through_gs_c_5(state, 0.0); }

// The same with q read anew each minute, alternating 100 and 101 kPa: every step changes the
// stresses (the strain jump of Eqs 6.41-6.43).
void BM_StepOneMinuteStressChange(benchmark::State& state) { step_through_gs_c_5(state, 1e3); }

// The GS-C-5 forecast over 300 min with 1-min outputs under the Chang & Zhang schedule.
void BM_ForecastGsC5(benchmark::State& state) {
  suffusion_predictor* p = make_handle(100e3);
  const auto schedule = suffusion::GradientSchedule::chang_zhang(600.0, 120.0, 18000.0);
  std::vector<suffusion_reading> path;
  for (const auto& b : schedule.breakpoints()) {
    if (b.time_s > 0.0) path.push_back({b.time_s, b.gradient, 50e3, 100e3});
  }
  std::vector<suffusion_output> outputs(301);
  size_t written = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(suffusion_forecast(p, path.data(), path.size(), 18000.0, 60.0,
                                                outputs.data(), outputs.size(), &written));
  }
  suffusion_destroy(p);
  state.counters["outputs"] = static_cast<double>(written);
}

BENCHMARK(BM_StepOneMinute)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_StepOneMinuteStressChange)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_ForecastGsC5)->Unit(benchmark::kMicrosecond);

}  // namespace

int main(int argc, char** argv) {
  benchmark::Initialize(&argc, argv);
  std::printf("bytes per handle: %zu\n", suffusion_handle_size());
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
