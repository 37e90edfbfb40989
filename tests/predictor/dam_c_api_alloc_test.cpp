// Zero heap allocations between suffusion_dam_create and suffusion_dam_destroy: this binary
// interposes malloc, calloc and realloc (allocation_counter.hpp) and counts the calls made
// while stepping, forecasting and searching for a threshold.
#include <gtest/gtest.h>

#include <vector>

#include "allocation_counter.hpp"
#include "dam_test_params.hpp"
#include "suffusion/dam.h"

namespace {

TEST(DamCApiAllocations, NoneBetweenCreateAndDestroy) {
  constexpr double day_s = 86400.0;
  const suffusion_dam_params params = dam_test::to_c(dam_test::thesis_dam(16));
  suffusion_dam* dam = nullptr;
  ASSERT_EQ(suffusion_dam_create(&params, nullptr, &dam, nullptr, 0), SUFFUSION_OK);
  std::vector<suffusion_dam_output> buffer(351);
  const suffusion_dam_reading path[] = {{200 * day_s, 5.0}, {450 * day_s, 3.0}};
  int failures = 0;

  test_support::start_counting();
  suffusion_dam_output out;
  for (int d = 1; d <= 100; ++d) {
    const suffusion_dam_reading r{d * day_s, 4.0 + 0.01 * d};
    failures += suffusion_dam_step(dam, &r, &out) != SUFFUSION_OK;
  }
  size_t written = 0;
  failures += suffusion_dam_forecast(dam, path, 2, 350 * day_s, day_s, buffer.data(), buffer.size(), &written) !=
              SUFFUSION_OK;
  double t = 0.0;
  failures += suffusion_dam_time_to_threshold(dam, path, 2, 350 * day_s, SUFFUSION_DAM_ERODED_FRACTION, 0, 0.2, &t) !=
              SUFFUSION_OK;
  const long allocations = test_support::stop_counting();

  suffusion_dam_destroy(dam);
  EXPECT_EQ(failures, 0);
  EXPECT_EQ(written, 351u);
  EXPECT_EQ(allocations, 0);
}

}  // namespace
