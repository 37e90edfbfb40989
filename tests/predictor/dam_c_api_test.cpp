// The dam model's C ABI: bad input of every kind, refused parameters named in the message, the
// step budget, the handle's size, and the ABI against the C++ model bit for bit.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <vector>

#include "dam_test_params.hpp"
#include "suffusion/dam.h"

namespace {

constexpr double day_s = 86400.0;

struct Dam {
  suffusion_dam* p = nullptr;
  explicit Dam(const suffusion_dam_settings* settings = nullptr) {
    const suffusion_dam_params params = dam_test::to_c(dam_test::thesis_dam(4));
    EXPECT_EQ(suffusion_dam_create(&params, settings, &p, nullptr, 0), SUFFUSION_OK);
  }
  ~Dam() { suffusion_dam_destroy(p); }
  Dam(const Dam&) = delete;
  Dam& operator=(const Dam&) = delete;
};

// The message of creating the thesis dam with one change, or "" when it is accepted.
template <class Change>
std::string refusal(Change change, suffusion_dam_settings* settings = nullptr) {
  suffusion_dam_params params = dam_test::to_c(dam_test::thesis_dam(4));
  change(params);
  suffusion_dam* dam = nullptr;
  char message[256];
  const suffusion_status status = suffusion_dam_create(&params, settings, &dam, message, sizeof message);
  EXPECT_EQ(status == SUFFUSION_OK, dam != nullptr);
  suffusion_dam_destroy(dam);
  return status == SUFFUSION_ERROR_INVALID_PARAMETER ? message : "";
}

TEST(DamCApi, TheHandleFitsIn64KiB) {
  EXPECT_LE(suffusion_dam_handle_size(), 64u * 1024u);
  EXPECT_GT(suffusion_dam_handle_size(), sizeof(suffusion::DamModelParams));
}

TEST(DamCApi, AnInvalidParameterIsNamedInTheMessage) {
  using P = suffusion_dam_params;
  EXPECT_EQ(refusal([](P&) {}), "");
  EXPECT_EQ(refusal([](P& p) { p.cell_count = 0; }), "parameter cell_count = 0: accepted 1 <= value <= 16");
  EXPECT_EQ(refusal([](P& p) { p.cell_count = 17; }), "parameter cell_count = 17: accepted 1 <= value <= 16");
  EXPECT_EQ(refusal([](P& p) { p.cells[2].area_m2 = -1.0; }), "parameter cells[2].area_m2 = -1: accepted > 0");
  EXPECT_EQ(refusal([](P& p) { p.cells[2].area_m2 = 1e7; }),
            "parameter cells[2].area_m2 = 10000000: accepted 0 < value <= 1000000 m^2");
  EXPECT_EQ(refusal([](P& p) { p.cells[0].gradient_per_head = 1e300; }),
            "parameter cells[0].gradient_per_head = 1.0000000000000001e+300: accepted 0 <= value <= 1000 1/m");
  EXPECT_EQ(refusal([](P& p) { p.total_fines_m2 = 3.4e-117; }),
            "parameter total_fines_m2 = 3.4000000000000003e-117: accepted >= 0.0001 m^2");
  EXPECT_EQ(refusal([](P& p) { p.discharge_shape_factor = INFINITY; }),
            "parameter discharge_shape_factor = inf: accepted 0 <= value <= 1000000");
  EXPECT_EQ(refusal([](P& p) {
              p.suffusion_strains = 0;
              p.initial_fines_content = 1.0 - 1e-16;
            }),
            "parameter residual_fines_erosion.residual_fines_content = 0.20000000000000001: accepted a value whose "
            "most eroded soil (f_c = f_rhs) has e < 2.97");
  EXPECT_EQ(refusal([](P& p) { p.strain_lag_s = NAN; }), "parameter strain_lag_s = nan: accepted >= 0");
  EXPECT_EQ(refusal([](P& p) { p.head_lag_s = -1.0; }), "parameter head_lag_s = -1: accepted >= 0");
  EXPECT_EQ(refusal([](P& p) { p.points[1].fines_cell = 4; }),
            "parameter points[1].fines_cell = 4: accepted -1 <= value <= 3");
  EXPECT_EQ(refusal([](P& p) { p.points[0].settlement_per_shear_strain[3] = INFINITY; }),
            "parameter points[0].settlement_per_shear_strain = inf: accepted -1e6 <= value <= 1e6 in every entry");
  EXPECT_EQ(refusal([](P& p) { p.points[1].settlement_per_head = -4e31; }),
            "parameter points[1].settlement_per_head = -3.9999999999999999e+31: accepted -1000000 <= value <= 1000000");
  EXPECT_EQ(refusal([](P& p) { p.permeability_law = 5; }),
            "parameter permeability_law = 5: accepted 0 (fines content, Eq 6.16) or 1 (porosity, Eq 7.10)");
  EXPECT_EQ(refusal([](P& p) { p.cells[3].resistance_share = 0.6; }),
            "parameter cells[3].resistance_share = 0.59999999999999998: accepted 0 <= value <= 0.55000000000100002");
  EXPECT_EQ(refusal([](P& p) { p.initial_head_m = 2e3; }),
            "parameter initial_head_m = 2000: accepted 0 <= value <= 1000 m");
  EXPECT_EQ(refusal([](P& p) { p.residual_fines_erosion.rate_coefficient = -1.0; }),
            "parameter residual_fines_erosion.rate_coefficient = -1: accepted >= 0");
  EXPECT_EQ(refusal([](P& p) { p.permeability_m_s = 2.0; }),
            "parameter permeability_m_s = 2: accepted 0 < value <= 1 m/s (file key permeability.k0)");
  EXPECT_EQ(refusal([](P& p) { p.initial_porosity = 0.8; }),
            "parameter initial_porosity = 0.80000000000000004: accepted a value with e_0 = value / (1 - value) in [0.1, "
            "2.97)");
  EXPECT_EQ(refusal([](P& p) { p.initial_porosity = 0.05; }),
            "parameter initial_porosity = 0.050000000000000003: accepted a value with e_0 = value / (1 - value) in "
            "[0.1, 2.97)");
  const std::string beyond_peak = refusal([](P& p) { p.cells[1].deviatoric_stress_Pa = 3.0 * p.cells[1].mean_stress_Pa; });
  EXPECT_EQ(beyond_peak.rfind("parameter cells[1].deviatoric_stress_Pa = 90000: accepted 0 <= value < ", 0), 0u)
      << beyond_peak;
  EXPECT_NE(refusal([](P& p) { p.soil.critical_friction_angle_rad = 0.0; }).find("soil.critical_friction_angle_rad"),
            std::string::npos);
  EXPECT_EQ(refusal([](P& p) {
              p.suffusion_strains = 0;
              p.soil.critical_friction_angle_rad = 0.0;  // not needed without the strains
            }),
            "");
  suffusion_dam_settings settings;
  suffusion_dam_default_settings(&settings);
  settings.max_step_s = 0.0;
  EXPECT_EQ(refusal([](P&) {}, &settings), "parameter settings.max_step_s = 0: accepted > 0");
  suffusion_dam_default_settings(&settings);
  settings.max_erosion_per_step = -0.1;
  EXPECT_EQ(refusal([](P&) {}, &settings), "parameter settings.max_erosion_per_step = -0.10000000000000001: accepted > 0");
  suffusion_dam_default_settings(&settings);
  settings.calibrated_head_max_m = -1.0;
  EXPECT_EQ(refusal([](P&) {}, &settings),
            "parameter settings.calibrated_head_max_m = -1: accepted >= settings.calibrated_head_min_m");
}

TEST(DamCApi, NullArguments) {
  Dam dam;
  const suffusion_dam_params params = dam_test::to_c(dam_test::thesis_dam(4));
  suffusion_dam* handle = nullptr;
  EXPECT_EQ(suffusion_dam_create(nullptr, nullptr, &handle, nullptr, 0), SUFFUSION_ERROR_NULL_ARGUMENT);
  EXPECT_EQ(suffusion_dam_create(&params, nullptr, nullptr, nullptr, 0), SUFFUSION_ERROR_NULL_ARGUMENT);
  const suffusion_dam_reading r{day_s, 4.0};
  suffusion_dam_output out;
  EXPECT_EQ(suffusion_dam_step(nullptr, &r, &out), SUFFUSION_ERROR_NULL_ARGUMENT);
  EXPECT_EQ(suffusion_dam_step(dam.p, nullptr, &out), SUFFUSION_ERROR_NULL_ARGUMENT);
  EXPECT_EQ(suffusion_dam_step(dam.p, &r, nullptr), SUFFUSION_ERROR_NULL_ARGUMENT);
  size_t written = 9;
  EXPECT_EQ(suffusion_dam_forecast(nullptr, &r, 1, day_s, day_s, &out, 1, &written), SUFFUSION_ERROR_NULL_ARGUMENT);
  EXPECT_EQ(suffusion_dam_forecast(dam.p, &r, 1, day_s, day_s, nullptr, 1, &written), SUFFUSION_ERROR_NULL_ARGUMENT);
  EXPECT_EQ(suffusion_dam_forecast(dam.p, &r, 1, day_s, day_s, &out, 1, nullptr), SUFFUSION_ERROR_NULL_ARGUMENT);
  EXPECT_EQ(suffusion_dam_forecast(dam.p, nullptr, 1, day_s, day_s, &out, 2, &written), SUFFUSION_ERROR_INVALID_PATH);
  EXPECT_EQ(written, 0u);
  double t = 0.0;
  EXPECT_EQ(suffusion_dam_time_to_threshold(nullptr, &r, 1, day_s, SUFFUSION_DAM_SETTLEMENT, 0, 0.1, &t),
            SUFFUSION_ERROR_NULL_ARGUMENT);
  EXPECT_EQ(suffusion_dam_time_to_threshold(dam.p, &r, 1, day_s, SUFFUSION_DAM_SETTLEMENT, 0, 0.1, nullptr),
            SUFFUSION_ERROR_NULL_ARGUMENT);
  suffusion_dam_destroy(nullptr);
  suffusion_dam_default_settings(nullptr);
}

// Bad readings change nothing: the next good one gives what a fresh handle gives.
TEST(DamCApi, BadReadingsAreRefusedAndChangeNothing) {
  Dam dam, fresh;
  suffusion_dam_output out, expected;
  for (const suffusion_dam_reading& bad : {suffusion_dam_reading{day_s, NAN}, suffusion_dam_reading{day_s, INFINITY},
                                           suffusion_dam_reading{day_s, -0.1}, suffusion_dam_reading{day_s, 1000.5},
                                           suffusion_dam_reading{NAN, 4.0}, suffusion_dam_reading{INFINITY, 4.0}}) {
    EXPECT_EQ(suffusion_dam_step(dam.p, &bad, &out), SUFFUSION_ERROR_INVALID_READING) << bad.time_s << " " << bad.head_m;
  }
  const suffusion_dam_reading first{day_s, 4.0};
  ASSERT_EQ(suffusion_dam_step(dam.p, &first, &out), SUFFUSION_OK);
  ASSERT_EQ(suffusion_dam_step(fresh.p, &first, &expected), SUFFUSION_OK);
  EXPECT_EQ(std::memcmp(&out, &expected, sizeof out), 0);
  for (const double time_s : {0.5 * day_s, day_s, -day_s}) {
    const suffusion_dam_reading back{time_s, 4.0};
    EXPECT_EQ(suffusion_dam_step(dam.p, &back, &out), SUFFUSION_ERROR_TIME_NOT_INCREASING) << time_s;
  }
  const suffusion_dam_reading second{2 * day_s, 4.1};
  ASSERT_EQ(suffusion_dam_step(dam.p, &second, &out), SUFFUSION_OK);
  ASSERT_EQ(suffusion_dam_step(fresh.p, &second, &expected), SUFFUSION_OK);
  EXPECT_EQ(std::memcmp(&out, &expected, sizeof out), 0);
  EXPECT_EQ(out.flags, 0u);
}

TEST(DamCApi, AHeadOutsideTheCalibratedRangeIsAFlag) {
  suffusion_dam_settings settings;
  suffusion_dam_default_settings(&settings);
  settings.calibrated_head_min_m = 1.0;
  settings.calibrated_head_max_m = 6.0;
  Dam dam(&settings);
  suffusion_dam_output out;
  suffusion_dam_reading r{day_s, 8.0};
  ASSERT_EQ(suffusion_dam_step(dam.p, &r, &out), SUFFUSION_OK);
  EXPECT_EQ(out.flags, SUFFUSION_FLAG_OUTSIDE_CALIBRATION);
  r = {2 * day_s, 0.5};
  ASSERT_EQ(suffusion_dam_step(dam.p, &r, &out), SUFFUSION_OK);
  EXPECT_EQ(out.flags, SUFFUSION_FLAG_OUTSIDE_CALIBRATION);
  r = {3 * day_s, 3.0};
  ASSERT_EQ(suffusion_dam_step(dam.p, &r, &out), SUFFUSION_OK);
  EXPECT_EQ(out.flags, 0u);
}

TEST(DamCApi, BadPathsBuffersAndQuantities) {
  Dam dam;
  suffusion_dam_output buffer[4];
  size_t written = 9;
  const suffusion_dam_reading ahead[] = {{10 * day_s, 4.0}};
  EXPECT_EQ(suffusion_dam_forecast(dam.p, ahead, 1, 10 * day_s, day_s, buffer, 4, &written),
            SUFFUSION_ERROR_BUFFER_TOO_SMALL);
  EXPECT_EQ(suffusion_dam_forecast(dam.p, ahead, 1, 10 * day_s, 1e-320, buffer, 4, &written),
            SUFFUSION_ERROR_BUFFER_TOO_SMALL);
  EXPECT_EQ(suffusion_dam_forecast(dam.p, ahead, 0, day_s, day_s, buffer, 4, &written), SUFFUSION_ERROR_INVALID_PATH);
  EXPECT_EQ(suffusion_dam_forecast(dam.p, ahead, 1, NAN, day_s, buffer, 4, &written), SUFFUSION_ERROR_INVALID_PATH);
  EXPECT_EQ(suffusion_dam_forecast(dam.p, ahead, 1, day_s, 0.0, buffer, 4, &written), SUFFUSION_ERROR_INVALID_PATH);
  const suffusion_dam_reading unordered[] = {{2 * day_s, 4.0}, {day_s, 4.0}};
  EXPECT_EQ(suffusion_dam_forecast(dam.p, unordered, 2, day_s, day_s, buffer, 4, &written),
            SUFFUSION_ERROR_INVALID_PATH);
  const suffusion_dam_reading bad_head[] = {{day_s, NAN}};
  EXPECT_EQ(suffusion_dam_forecast(dam.p, bad_head, 1, day_s, day_s, buffer, 4, &written),
            SUFFUSION_ERROR_INVALID_PATH);
  EXPECT_EQ(written, 0u);
  EXPECT_EQ(suffusion_dam_forecast(dam.p, ahead, 1, 3 * day_s, day_s, buffer, 4, &written), SUFFUSION_OK);
  EXPECT_EQ(written, 4u);
  double t = 0.0;
  EXPECT_EQ(suffusion_dam_time_to_threshold(dam.p, ahead, 1, day_s, 7, 0, 0.1, &t), SUFFUSION_ERROR_INVALID_PARAMETER);
  EXPECT_EQ(suffusion_dam_time_to_threshold(dam.p, ahead, 1, day_s, -1, 0, 0.1, &t), SUFFUSION_ERROR_INVALID_PARAMETER);
  EXPECT_EQ(suffusion_dam_time_to_threshold(dam.p, ahead, 1, day_s, SUFFUSION_DAM_FINES_CONTENT, 2, 0.1, &t),
            SUFFUSION_ERROR_INVALID_PARAMETER);
  EXPECT_EQ(suffusion_dam_time_to_threshold(dam.p, ahead, 1, day_s, SUFFUSION_DAM_ERODED_FRACTION, 99, NAN, &t),
            SUFFUSION_ERROR_INVALID_PATH);
  EXPECT_TRUE(std::isinf(t));
  EXPECT_EQ(suffusion_dam_time_to_threshold(dam.p, ahead, 1, day_s, SUFFUSION_DAM_ERODED_FRACTION, 99, 0.5, &t),
            SUFFUSION_OK);
}

// A call needing more than SUFFUSION_MAX_STEPS_PER_CALL sub-steps is refused before it marches,
// and changes nothing.
TEST(DamCApi, ACallTooFarAheadIsRefusedAndChangesNothing) {
  suffusion_dam_settings settings;
  suffusion_dam_default_settings(&settings);
  settings.max_step_s = 1.0;
  Dam dam(&settings), fresh(&settings);
  suffusion_dam_output out, expected;
  const double beyond_budget_s = SUFFUSION_MAX_STEPS_PER_CALL + 10.0;
  suffusion_dam_reading r{beyond_budget_s, 4.0};
  EXPECT_EQ(suffusion_dam_step(dam.p, &r, &out), SUFFUSION_ERROR_TOO_MANY_STEPS);
  r.time_s = 1e300;
  EXPECT_EQ(suffusion_dam_step(dam.p, &r, &out), SUFFUSION_ERROR_TOO_MANY_STEPS);
  const suffusion_dam_reading far[] = {{beyond_budget_s, 4.0}};
  suffusion_dam_output buffer[3];
  size_t written = 9;
  EXPECT_EQ(suffusion_dam_forecast(dam.p, far, 1, beyond_budget_s, beyond_budget_s / 2, buffer, 3, &written),
            SUFFUSION_ERROR_TOO_MANY_STEPS);
  EXPECT_EQ(written, 0u);
  double t = 0.0;
  EXPECT_EQ(suffusion_dam_time_to_threshold(dam.p, far, 1, beyond_budget_s, SUFFUSION_DAM_ERODED_FRACTION, 0, 0.99, &t),
            SUFFUSION_ERROR_TOO_MANY_STEPS);
  r = {600.0, 4.0};
  ASSERT_EQ(suffusion_dam_step(dam.p, &r, &out), SUFFUSION_OK);
  ASSERT_EQ(suffusion_dam_step(fresh.p, &r, &expected), SUFFUSION_OK);
  EXPECT_EQ(std::memcmp(&out, &expected, sizeof out), 0);
}

// The ABI maps every field: stepping, forecasting and searching through it give the C++
// model's results bit for bit (all cells and points in use).
TEST(DamCApi, TheAbiGivesTheCxxModelsResults) {
  suffusion::DamModelParams cxx = dam_test::thesis_dam(16);
  cxx.point_count = 8;
  for (int j = 2; j < 8; ++j) {
    cxx.points[j] = cxx.points[j % 2];
    cxx.points[j].settlement_per_head *= j;
    cxx.points[j].fines_cell = 2 * j;
  }
  const suffusion_dam_params params = dam_test::to_c(cxx);
  suffusion_dam* dam = nullptr;
  ASSERT_EQ(suffusion_dam_create(&params, nullptr, &dam, nullptr, 0), SUFFUSION_OK);
  suffusion::DamModel model(cxx, suffusion::DamSettings{});
  suffusion_dam_output out;
  suffusion::DamOutput expected{};
  for (int d = 1; d <= 30; ++d) {
    const suffusion_dam_reading r{d * day_s, 4.0 + 0.1 * d};
    ASSERT_EQ(suffusion_dam_step(dam, &r, &out), SUFFUSION_OK);
    ASSERT_EQ(model.step({r.time_s, r.head_m}, expected), SUFFUSION_OK);
    ASSERT_EQ(std::memcmp(&out, &expected, sizeof out), 0) << d;
  }
  const suffusion_dam_reading path[] = {{40 * day_s, 5.0}, {60 * day_s, 3.0}};
  std::vector<suffusion_dam_output> rows(41);
  std::vector<suffusion::DamOutput> expected_rows(41);
  size_t written = 0, expected_written = 0;
  ASSERT_EQ(suffusion_dam_forecast(dam, path, 2, 40 * day_s, day_s, rows.data(), rows.size(), &written), SUFFUSION_OK);
  const suffusion::DamReading cxx_path[] = {{40 * day_s, 5.0}, {60 * day_s, 3.0}};
  ASSERT_EQ(model.forecast(cxx_path, 2, 40 * day_s, day_s, expected_rows.data(), expected_rows.size(), &expected_written),
            SUFFUSION_OK);
  ASSERT_EQ(written, expected_written);
  EXPECT_EQ(std::memcmp(rows.data(), expected_rows.data(), written * sizeof rows[0]), 0);
  double t = 0.0, expected_t = 1.0;
  ASSERT_EQ(suffusion_dam_time_to_threshold(dam, path, 2, 300 * day_s, SUFFUSION_DAM_SETTLEMENT, 5, 0.05, &t),
            SUFFUSION_OK);
  ASSERT_EQ(model.time_to_threshold(cxx_path, 2, 300 * day_s, suffusion::DamModel::Quantity::settlement, 5, 0.05,
                                    &expected_t),
            SUFFUSION_OK);
  EXPECT_EQ(t, expected_t);
  suffusion_dam_destroy(dam);
}

}  // namespace
