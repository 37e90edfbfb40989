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

// Sensor updates one minute apart on a slowly rising gradient (GS-C-1 stresses, no failure).
void BM_StepOneMinute(benchmark::State& state) {
  suffusion_predictor* p = make_handle(0.0);
  suffusion_output out;
  double t = 0.0;
  for (auto _ : state) {
    t += 60.0;
    const suffusion_reading r{t, 1e-5 * t, 50e3, 0.0};
    benchmark::DoNotOptimize(suffusion_step(p, &r, &out));
  }
  suffusion_destroy(p);
  state.SetLabel("ns per step = time per iteration");
}

// The same with q read anew each minute (GS-C-5 level, +-1 kPa): every step changes stresses.
void BM_StepOneMinuteStressChange(benchmark::State& state) {
  suffusion_predictor* p = make_handle(100e3);
  suffusion_output out;
  double t = 0.0;
  int k = 0;
  for (auto _ : state) {
    t += 60.0;
    const suffusion_reading r{t, 1e-5 * t, 50e3, 100e3 + 1e3 * (++k % 2)};
    benchmark::DoNotOptimize(suffusion_step(p, &r, &out));
  }
  suffusion_destroy(p);
}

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

BENCHMARK(BM_StepOneMinute);
BENCHMARK(BM_StepOneMinuteStressChange);
BENCHMARK(BM_ForecastGsC5)->Unit(benchmark::kMicrosecond);

}  // namespace

int main(int argc, char** argv) {
  benchmark::Initialize(&argc, argv);
  std::printf("bytes per handle: %zu\n", suffusion_handle_size());
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
