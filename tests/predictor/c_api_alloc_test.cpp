// Zero heap allocations between create and destroy: this test binary interposes malloc,
// calloc and realloc (operator new calls malloc) and counts the calls made while stepping,
// forecasting and searching for a threshold.
#include <gtest/gtest.h>

#include <vector>

#include "allocation_counter.hpp"
#include "suffusion/predictor.h"

namespace {

TEST(CApiAllocations, TheCounterSeesAllocations) {
  test_support::start_counting();
  auto* volatile v = new std::vector<double>(100);  // volatile: the allocations are not elided
  const long allocations = test_support::stop_counting();
  delete v;
  EXPECT_EQ(allocations, 2);  // the vector object and its storage
}

TEST(CApiAllocations, NoneBetweenCreateAndDestroy) {
  suffusion_params params;
  suffusion_default_params(&params);
  suffusion_predictor* p = nullptr;
  ASSERT_EQ(suffusion_create(&params, nullptr, &p, nullptr, 0), SUFFUSION_OK);
  suffusion_output buffer[121];
  const suffusion_reading path[] = {{9000.0, 2.0, 50e3, 100e3}, {20000.0, 3.0, 55e3, 90e3}};
  int failures = 0;

  test_support::start_counting();
  for (int k = 1; k <= 100; ++k) {
    // q varies around 100 kPa, so the stress-change path runs too.
    const suffusion_reading r{60.0 * k, 0.01 * k, 50e3, 100e3 + 1e3 * (k % 3)};
    suffusion_output out;
    failures += suffusion_step(p, &r, &out) != SUFFUSION_OK;
  }
  size_t written = 0;
  failures += suffusion_forecast(p, path, 2, 7200.0, 60.0, buffer, 121, &written) != SUFFUSION_OK;
  double t = 0.0;
  failures += suffusion_time_to_threshold(p, path, 2, 7200.0, 0.3, &t) != SUFFUSION_OK;
  const long allocations = test_support::stop_counting();

  suffusion_destroy(p);
  EXPECT_EQ(failures, 0);
  EXPECT_EQ(written, 121u);
  EXPECT_EQ(allocations, 0);
}

}  // namespace
