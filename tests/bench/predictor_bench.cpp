// Predictor speed, as monitoring software sees it: one sensor update (suffusion_step, one
// minute of the laboratory schedule), one full forecast (the GS-C-5 schedule over 5 h with
// 1-min outputs), and the memory of a handle; for the dam model (suffusion/dam.h), one daily
// head reading and a 350-day forecast of the thesis §7.4 dam.
//
// Run: build/release/tests/predictor_bench   (build the release preset first)
#include <benchmark/benchmark.h>

#include <cstdio>
#include <vector>

#include "../predictor/dam_test_params.hpp"
#include "suffusion/dam.h"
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

suffusion_dam* make_dam(int cells) {
  const suffusion_dam_params params = dam_test::to_c(dam_test::thesis_dam(cells));
  suffusion_dam* dam = nullptr;
  suffusion_dam_create(&params, nullptr, &dam, nullptr, 0);
  return dam;
}

constexpr double day_s = 86400.0;

// Daily head readings through the thesis dam's 350 days (the head swinging around 4 m), a
// fresh handle each iteration, so that every step erodes as the dam does: ns_per_step =
// iteration time / 350, ns_per_cell = that / N.
void BM_DamDailyStep(benchmark::State& state) {
  const auto cells = static_cast<int>(state.range(0));
  std::vector<suffusion_dam_reading> readings;
  for (int d = 1; d <= 350; ++d) readings.push_back({d * day_s, 4.0 + 0.3 * (d % 7) / 7.0});
  suffusion_dam_output out;
  for (auto _ : state) {
    suffusion_dam* dam = make_dam(cells);
    for (const suffusion_dam_reading& r : readings) benchmark::DoNotOptimize(suffusion_dam_step(dam, &r, &out));
    suffusion_dam_destroy(dam);
  }
  const double steps = static_cast<double>(readings.size()) * static_cast<double>(state.iterations());
  state.counters["ns_per_step"] = benchmark::Counter(steps * 1e-9, benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
  state.counters["ns_per_cell"] =
      benchmark::Counter(steps * cells * 1e-9, benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
}

// The 350-day forecast under a constant 4-m head, from the start, with an output every
// range(1) days (the sub-steps at most that long).
void BM_DamForecast350Days(benchmark::State& state) {
  suffusion_dam* dam = make_dam(static_cast<int>(state.range(0)));
  const double interval_s = static_cast<double>(state.range(1)) * day_s;
  const suffusion_dam_reading path[] = {{350 * day_s, 4.0}};
  std::vector<suffusion_dam_output> outputs(351);
  size_t written = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(
        suffusion_dam_forecast(dam, path, 1, 350 * day_s, interval_s, outputs.data(), outputs.size(), &written));
  }
  suffusion_dam_destroy(dam);
  state.counters["outputs"] = static_cast<double>(written);
}

BENCHMARK(BM_StepOneMinute)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_StepOneMinuteStressChange)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_ForecastGsC5)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_DamDailyStep)->Arg(1)->Arg(4)->Arg(8)->Arg(16)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_DamForecast350Days)->Args({4, 1})->Args({8, 1})->Args({8, 7})->Args({8, 14})->Unit(benchmark::kMicrosecond);

}  // namespace

int main(int argc, char** argv) {
  benchmark::Initialize(&argc, argv);
  std::printf("bytes per handle: %zu (dam: %zu)\n", suffusion_handle_size(), suffusion_dam_handle_size());
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
