// Zero heap allocations between suffusion_dam_filter_create and _destroy: this binary interposes
// malloc, calloc and realloc (allocation_counter.hpp) and counts the calls made while stepping
// with and without observations, forecasting and searching for a threshold.
#include <gtest/gtest.h>

#include <vector>

#include "allocation_counter.hpp"
#include "dam_test_params.hpp"
#include "suffusion/assimilation.h"

namespace {

TEST(DamFilterAllocations, NoneBetweenCreateAndDestroy) {
  constexpr double day_s = 86400.0;
  const suffusion_dam_params params = dam_test::to_c(dam_test::thesis_dam(8));
  suffusion_dam_filter* filter = nullptr;
  ASSERT_EQ(suffusion_dam_filter_create(&params, nullptr, nullptr, &filter, nullptr, 0), SUFFUSION_OK);
  std::vector<suffusion_dam_forecast_row> rows(351);
  const suffusion_dam_reading path[] = {{200 * day_s, 5.0}, {450 * day_s, 3.0}};
  int failures = 0;

  test_support::start_counting();
  suffusion_dam_filter_output out;
  for (int d = 1; d <= 30; ++d) {
    const suffusion_dam_reading r{d * day_s, 4.0 + 0.01 * d};
    const suffusion_dam_observation seen[] = {{SUFFUSION_OBSERVE_SETTLEMENT, 0, 1e-4 * d, 3e-4},
                                              {SUFFUSION_OBSERVE_FINES_CONTENT, 1, 0.39, 0.01}};
    failures += suffusion_dam_filter_step(filter, &r, seen, d % 3 == 0 ? 0 : 2, &out) != SUFFUSION_OK;
  }
  size_t written = 0;
  failures += suffusion_dam_filter_forecast(filter, path, 2, 350 * day_s, day_s, SUFFUSION_DAM_SETTLEMENT, 0,
                                            rows.data(), rows.size(), &written) != SUFFUSION_OK;
  double median = 0.0, q05 = 0.0;
  failures += suffusion_dam_filter_time_to_threshold(filter, path, 2, 350 * day_s, SUFFUSION_DAM_ERODED_FRACTION, 0,
                                                     0.2, &median, &q05) != SUFFUSION_OK;
  const long allocations = test_support::stop_counting();

  suffusion_dam_filter_destroy(filter);
  EXPECT_EQ(failures, 0);
  EXPECT_EQ(written, 351u);
  EXPECT_EQ(allocations, 0);
}

}  // namespace
