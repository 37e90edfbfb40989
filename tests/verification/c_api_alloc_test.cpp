// Zero heap allocations between create and destroy: this test binary interposes malloc,
// calloc and realloc (operator new calls malloc) and counts the calls made while stepping,
// forecasting and searching for a threshold.
#include <gtest/gtest.h>

#include <atomic>
#include <cstddef>
#include <vector>

#include "suffusion/predictor.h"

extern "C" void* __libc_malloc(std::size_t);
extern "C" void* __libc_calloc(std::size_t, std::size_t);
extern "C" void* __libc_realloc(void*, std::size_t);

namespace {
std::atomic<bool> counting{false};
std::atomic<long> allocations{0};
}  // namespace

extern "C" void* malloc(std::size_t size) {
  if (counting.load(std::memory_order_relaxed)) allocations.fetch_add(1, std::memory_order_relaxed);
  return __libc_malloc(size);
}
extern "C" void* calloc(std::size_t count, std::size_t size) {
  if (counting.load(std::memory_order_relaxed)) allocations.fetch_add(1, std::memory_order_relaxed);
  return __libc_calloc(count, size);
}
extern "C" void* realloc(void* pointer, std::size_t size) {
  if (counting.load(std::memory_order_relaxed)) allocations.fetch_add(1, std::memory_order_relaxed);
  return __libc_realloc(pointer, size);
}

namespace {

TEST(CApiAllocations, TheCounterSeesAllocations) {
  allocations = 0;
  counting = true;
  std::vector<double>* v = new std::vector<double>(100);
  counting = false;
  delete v;
  EXPECT_GE(allocations.load(), 2);  // the vector object and its storage
}

TEST(CApiAllocations, NoneBetweenCreateAndDestroy) {
  suffusion_params params;
  suffusion_default_params(&params);
  suffusion_predictor* p = nullptr;
  ASSERT_EQ(suffusion_create(&params, nullptr, &p, nullptr, 0), SUFFUSION_OK);
  suffusion_output buffer[121];
  const suffusion_reading path[] = {{9000.0, 2.0, 50e3, 100e3}, {20000.0, 3.0, 55e3, 90e3}};
  int failures = 0;

  allocations = 0;
  counting = true;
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
  counting = false;

  suffusion_destroy(p);
  EXPECT_EQ(failures, 0);
  EXPECT_EQ(written, 121u);
  EXPECT_EQ(allocations.load(), 0);
}

}  // namespace
