// The predictor's C ABI: status codes and messages, bad input of every kind, stepping against
// the C++ integrator, forecasts that leave the state alone, time to a threshold, and threads
// with their own handles reproducing the serial results bit for bit.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <string>
#include <thread>
#include <vector>

#include "suffusion/predictor.h"
#include "suffusion/predictor/element_integrators.hpp"
#include "suffusion/predictor/thesis_cases.hpp"

namespace {

struct Handle {
  suffusion_predictor* p = nullptr;
  Handle() {
    suffusion_params params;
    suffusion_default_params(&params);
    EXPECT_EQ(suffusion_create(&params, nullptr, &p, nullptr, 0), SUFFUSION_OK);
  }
  ~Handle() { suffusion_destroy(p); }
};

// GS-C-5 stresses (the default params): sigma'_r = 50 kPa, q = 100 kPa.
constexpr double confining_Pa = 50e3;
constexpr double deviatoric_Pa = 100e3;

suffusion_reading reading(double time_s, double gradient, double sigma_r = confining_Pa,
                          double q = deviatoric_Pa) {
  return {time_s, gradient, sigma_r, q};
}

const suffusion::GradientSchedule chang_zhang =
    suffusion::GradientSchedule::chang_zhang(600.0, 120.0, 18000.0);

TEST(CApi, StatusMessagesComeFromOneList) {
  EXPECT_STREQ(suffusion_status_message(SUFFUSION_OK), "ok");
  EXPECT_STREQ(suffusion_status_message(SUFFUSION_ERROR_TIME_NOT_INCREASING),
               "a time is not later than the one before it");
  EXPECT_STREQ(suffusion_status_message(static_cast<suffusion_status>(7)),
               "the handle could not be allocated");
  // The library, its header and the project agree on the version.
  EXPECT_STREQ(suffusion_version(), SUFFUSION_PROJECT_VERSION);
  EXPECT_EQ(std::to_string(SUFFUSION_VERSION_MAJOR) + "." + std::to_string(SUFFUSION_VERSION_MINOR) +
                "." + std::to_string(SUFFUSION_VERSION_PATCH),
            SUFFUSION_PROJECT_VERSION);
}

TEST(CApi, InvalidParameterIsNamedInTheMessage) {
  suffusion_params params;
  suffusion_default_params(&params);
  params.erosion.rate_coefficient = -1.0;
  suffusion_predictor* p = nullptr;
  char message[160];
  EXPECT_EQ(suffusion_create(&params, nullptr, &p, message, sizeof message),
            SUFFUSION_ERROR_INVALID_PARAMETER);
  EXPECT_EQ(p, nullptr);
  EXPECT_STREQ(message,
               "parameter erosion.rate_coefficient = -1: accepted > 0 s^-1 (m/s)^-a_e (file key "
               "erosion.lambda_e)");

  suffusion_default_params(&params);
  params.initial_fines_content = 1.0;
  EXPECT_EQ(suffusion_create(&params, nullptr, &p, message, sizeof message),
            SUFFUSION_ERROR_INVALID_PARAMETER);
  EXPECT_STREQ(message,
               "parameter initial_fines_content = 1: accepted 0 < value < 1 (file key sample.fines_content)");

  suffusion_default_params(&params);
  params.confining_stress_Pa = -5.0;
  EXPECT_EQ(suffusion_create(&params, nullptr, &p, message, sizeof message),
            SUFFUSION_ERROR_INVALID_PARAMETER);
  EXPECT_STREQ(message,
               "parameter confining_stress_Pa = -5: accepted 0 < value <= 10000000 Pa (file key "
               "stress.confining)");

  suffusion_default_params(&params);
  params.soil.critical_friction_angle_rad = 0.0;  // M_c = 0: no strength
  EXPECT_EQ(suffusion_create(&params, nullptr, &p, message, sizeof message),
            SUFFUSION_ERROR_INVALID_PARAMETER);
  EXPECT_NE(std::strstr(message, "soil.critical_friction_angle_rad"), nullptr) << message;
  EXPECT_NE(std::strstr(message, "critical_state.phi_c"), nullptr) << message;

  suffusion_default_params(&params);
  suffusion_settings settings;
  suffusion_default_settings(&settings);
  settings.max_step_s = 0.0;
  EXPECT_EQ(suffusion_create(&params, &settings, &p, message, sizeof message),
            SUFFUSION_ERROR_INVALID_PARAMETER);
  EXPECT_STREQ(message, "parameter settings.max_step_s = 0: accepted > 0");
}

TEST(CApi, BadReadingsAndNullArguments) {
  Handle h;
  suffusion_output out;
  EXPECT_EQ(suffusion_step(h.p, nullptr, &out), SUFFUSION_ERROR_NULL_ARGUMENT);
  EXPECT_EQ(suffusion_create(nullptr, nullptr, nullptr, nullptr, 0), SUFFUSION_ERROR_NULL_ARGUMENT);
  for (const suffusion_reading& bad :
       {reading(60.0, NAN), reading(INFINITY, 1.0), reading(60.0, -0.5), reading(60.0, 0.5, 0.0),
        reading(60.0, 0.5, -1e3), reading(60.0, 0.5, NAN), reading(60.0, 0.5, 50e3, -1.0),
        reading(60.0, 0.5, 50e3, INFINITY), reading(60.0, 0.5, 6.8e38), reading(60.0, 0.5, 50e3, 2e7),
        reading(60.0, 1e4)}) {
    EXPECT_EQ(suffusion_step(h.p, &bad, &out), SUFFUSION_ERROR_INVALID_READING)
        << bad.time_s << " " << bad.hydraulic_gradient << " " << bad.confining_stress_Pa << " "
        << bad.deviatoric_stress_Pa;
  }
  suffusion_reading r = reading(60.0, 0.5);
  EXPECT_EQ(suffusion_step(h.p, &r, &out), SUFFUSION_OK);
  r = reading(30.0, 0.5);
  EXPECT_EQ(suffusion_step(h.p, &r, &out), SUFFUSION_ERROR_TIME_NOT_INCREASING);
  r = reading(60.0, 0.5);
  EXPECT_EQ(suffusion_step(h.p, &r, &out), SUFFUSION_ERROR_TIME_NOT_INCREASING);
  suffusion_flux_reading flux{90.0, NAN, confining_Pa, deviatoric_Pa};
  EXPECT_EQ(suffusion_step_flux(h.p, &flux, &out), SUFFUSION_ERROR_INVALID_READING);
  flux.flux_m_s = -1e-5;
  EXPECT_EQ(suffusion_step_flux(h.p, &flux, &out), SUFFUSION_ERROR_INVALID_READING);
  flux = {90.0, 1e-6, -1.0, deviatoric_Pa};
  EXPECT_EQ(suffusion_step_flux(h.p, &flux, &out), SUFFUSION_ERROR_INVALID_READING);
  EXPECT_EQ(suffusion_step_flux(h.p, nullptr, &out), SUFFUSION_ERROR_NULL_ARGUMENT);
  r = reading(120.0, 20.0);  // above the calibrated range: a flag, not an error
  EXPECT_EQ(suffusion_step(h.p, &r, &out), SUFFUSION_OK);
  EXPECT_TRUE(out.flags & SUFFUSION_FLAG_OUTSIDE_CALIBRATION);
  suffusion_output buffer[4];
  size_t written = 99;
  const suffusion_reading back[] = {reading(100.0, 1.0)};  // earlier than the handle's time
  EXPECT_EQ(suffusion_forecast(h.p, back, 1, 180.0, 60.0, buffer, 4, &written), SUFFUSION_ERROR_INVALID_PATH);
  EXPECT_EQ(written, 0u);
  const suffusion_reading ahead[] = {reading(1000.0, 1.0)};
  EXPECT_EQ(suffusion_forecast(h.p, ahead, 1, 600.0, 60.0, buffer, 4, &written),
            SUFFUSION_ERROR_BUFFER_TOO_SMALL);
  // An interval so small that the rows overflow any integer: too small a buffer, not undefined
  // behaviour (found by fuzzing).
  EXPECT_EQ(suffusion_forecast(h.p, ahead, 1, 600.0, 1e-320, buffer, 4, &written), SUFFUSION_ERROR_BUFFER_TOO_SMALL);
  const suffusion_reading no_confinement[] = {reading(1000.0, 1.0, 0.0)};
  EXPECT_EQ(suffusion_forecast(h.p, no_confinement, 1, 180.0, 60.0, buffer, 4, &written),
            SUFFUSION_ERROR_INVALID_PATH);
}

// Each call's work is bounded: a reading, forecast or search too far ahead for max_step_s is
// refused after SUFFUSION_MAX_STEPS_PER_CALL steps, and the handle is left as it was (the
// next reading steps from where the handle stood). A fuzzed input with a reading 1e300 s ahead
// ran without end before.
TEST(CApi, ACallTooFarAheadIsRefusedAndChangesNothing) {
  Handle h;
  suffusion_output out;
  suffusion_reading r = reading(60.0, 0.0);
  ASSERT_EQ(suffusion_step(h.p, &r, &out), SUFFUSION_OK);
  const suffusion_output before = out;
  r = reading(1e300, 0.0);  // no gradient: nothing erodes or fails, and the march goes on
  EXPECT_EQ(suffusion_step(h.p, &r, &out), SUFFUSION_ERROR_TOO_MANY_STEPS);
  const double beyond_budget_s = 60.0 * (SUFFUSION_MAX_STEPS_PER_CALL + 10.0);  // max_step_s = 60
  const suffusion_reading far[] = {reading(60.0 + beyond_budget_s, 0.0)};
  double time_s = 0.0;
  EXPECT_EQ(suffusion_time_to_threshold(h.p, far, 1, beyond_budget_s, 0.99, &time_s), SUFFUSION_ERROR_TOO_MANY_STEPS);
  suffusion_output buffer[3];
  size_t written = 99;
  EXPECT_EQ(suffusion_forecast(h.p, far, 1, beyond_budget_s, beyond_budget_s / 2, buffer, 3, &written),
            SUFFUSION_ERROR_TOO_MANY_STEPS);
  EXPECT_EQ(written, 0u);
  r = reading(120.0, 0.5);
  ASSERT_EQ(suffusion_step(h.p, &r, &out), SUFFUSION_OK);
  EXPECT_DOUBLE_EQ(out.time_s, 120.0);
  EXPECT_GT(out.mass_loss_ratio, before.mass_loss_ratio);
}

// Readings every minute follow the schedule exactly (its breakpoints fall on whole minutes),
// so stepping the handle reproduces integrate_rk4 at 60-s steps.
TEST(CApi, SteppingMatchesTheCxxIntegrator) {
  suffusion_params params;
  suffusion_default_params(&params);
  params.deviatoric_stress_Pa = 0.0;  // GS-C-1: no failure within the test
  suffusion_predictor* p = nullptr;
  ASSERT_EQ(suffusion_create(&params, nullptr, &p, nullptr, 0), SUFFUSION_OK);

  const suffusion::ElementParams cxx = suffusion::thesis_laboratory_params(0.0);
  const suffusion::ElementSeries expected =
      suffusion::integrate_rk4(suffusion::ElementModel(cxx), chang_zhang, {7200.0, 60.0}, 60.0);
  ASSERT_EQ(expected.rows.size(), 121u);
  for (std::size_t k = 1; k < expected.rows.size(); ++k) {
    const suffusion_reading r = reading(expected.time_s[k], chang_zhang.at(expected.time_s[k]), 50e3, 0.0);
    suffusion_output out;
    ASSERT_EQ(suffusion_step(p, &r, &out), SUFFUSION_OK);
    ASSERT_NEAR(out.mass_loss_ratio, expected.rows[k].mass_loss, 1e-13) << k;
    ASSERT_NEAR(out.axial_strain, expected.rows[k].axial_strain, 1e-13) << k;
  }
  suffusion_destroy(p);
}

TEST(CApi, ForecastLeavesTheStateAndAgreesWithStepping) {
  Handle forecaster, stepper;
  const suffusion_reading path[] = {reading(1800.0, 1.0), reading(3600.0, 2.0)};
  std::vector<suffusion_output> buffer(61);
  size_t written = 0;
  ASSERT_EQ(suffusion_forecast(forecaster.p, path, 2, 3600.0, 60.0, buffer.data(), buffer.size(), &written),
            SUFFUSION_OK);
  ASSERT_EQ(written, 61u);
  // A second forecast from the unchanged state is identical.
  std::vector<suffusion_output> again(61);
  ASSERT_EQ(suffusion_forecast(forecaster.p, path, 2, 3600.0, 60.0, again.data(), again.size(), &written),
            SUFFUSION_OK);
  EXPECT_EQ(std::memcmp(buffer.data(), again.data(), sizeof(suffusion_output) * 61), 0);
  // Stepping the same input minute by minute lands on the same states.
  for (std::size_t k = 1; k < written; ++k) {
    const double t = 60.0 * static_cast<double>(k);
    const double i = t <= 1800.0 ? t / 1800.0 : 1.0 + (t - 1800.0) / 1800.0;
    const suffusion_reading r = reading(t, i);
    suffusion_output out;
    ASSERT_EQ(suffusion_step(stepper.p, &r, &out), SUFFUSION_OK);
    ASSERT_NEAR(out.mass_loss_ratio, buffer[k].mass_loss_ratio, 1e-12) << k;
  }
  double threshold_time = 0.0;
  ASSERT_EQ(suffusion_time_to_threshold(forecaster.p, path, 2, 3600.0, buffer[40].mass_loss_ratio,
                                        &threshold_time),
            SUFFUSION_OK);
  EXPECT_NEAR(threshold_time, 2400.0, 1.0);  // within a second of the row that reaches it
  ASSERT_EQ(suffusion_time_to_threshold(forecaster.p, path, 2, 3600.0, 0.99, &threshold_time), SUFFUSION_OK);
  EXPECT_TRUE(std::isinf(threshold_time));
}

// A measured flux q stands for the gradient q / k: the same step as with that gradient.
TEST(CApi, FluxReadingsUseDarcysLaw) {
  Handle by_flux, by_gradient;
  suffusion_output a, b;
  const suffusion_reading first = reading(60.0, 0.5);
  ASSERT_EQ(suffusion_step(by_flux.p, &first, &a), SUFFUSION_OK);
  ASSERT_EQ(suffusion_step(by_gradient.p, &first, &b), SUFFUSION_OK);
  const double gradient = 0.8;
  const suffusion_reading direct = reading(120.0, gradient);
  const suffusion_flux_reading flux{120.0, gradient * a.permeability_m_s, confining_Pa, deviatoric_Pa};
  ASSERT_EQ(suffusion_step_flux(by_flux.p, &flux, &a), SUFFUSION_OK);
  ASSERT_EQ(suffusion_step(by_gradient.p, &direct, &b), SUFFUSION_OK);
  EXPECT_NEAR(a.hydraulic_gradient, gradient, 1e-15);
  EXPECT_EQ(a.mass_loss_ratio, b.mass_loss_ratio);
}

// 240 one-minute steps of the Chang-Zhang schedule on a fresh handle, with each step's status.
struct HandleRun {
  std::vector<suffusion_status> statuses;
  std::vector<suffusion_output> outputs;
};
HandleRun run_handle() {
  Handle h;
  HandleRun run;
  for (int k = 1; k <= 240; ++k) {
    const suffusion_reading r = reading(60.0 * k, chang_zhang.at(60.0 * k));
    suffusion_output out;
    run.statuses.push_back(suffusion_step(h.p, &r, &out));
    run.outputs.push_back(out);
  }
  return run;
}

TEST(CApi, ThreadsWithTheirOwnHandlesReproduceTheSerialResult) {
  const HandleRun serial = run_handle();
  const std::vector<suffusion_status> all_ok(240, SUFFUSION_OK);
  ASSERT_EQ(serial.statuses, all_ok);
  std::vector<HandleRun> parallel(4);
  std::vector<std::thread> threads;
  for (auto& result : parallel) threads.emplace_back([&result] { result = run_handle(); });
  for (auto& t : threads) t.join();
  for (const HandleRun& result : parallel) {
    EXPECT_EQ(result.statuses, all_ok);
    ASSERT_EQ(result.outputs.size(), serial.outputs.size());
    EXPECT_EQ(std::memcmp(result.outputs.data(), serial.outputs.data(), sizeof(suffusion_output) * serial.outputs.size()),
              0);
  }
}

}  // namespace
