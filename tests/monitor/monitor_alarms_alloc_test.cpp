// Zero heap allocations in AlarmBook::assess(): this binary interposes malloc, calloc and
// realloc (allocation_counter.hpp; operator new calls malloc) and counts the calls made while two
// points' alarms of every kind are raised and cleared, over the chi-square table and beyond it.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "allocation_counter.hpp"
#include "suffusion/monitor/alarms.hpp"

namespace suffusion::monitor {
namespace {

TEST(AlarmAllocations, NoneInAssess) {
  constexpr double day_s = 86400.0;
  AlarmSettings settings;
  settings.limits = {
      {.point = 0, .quantity = 0, .warning_lead_s = 30 * day_s, .alarm_lead_s = 14 * day_s},
      {.point = 1, .quantity = 1, .warning_lead_s = 10 * day_s, .alarm_lead_s = 5 * day_s},
      {.point = 1, .quantity = 2, .warning_lead_s = 20 * day_s, .alarm_lead_s = 0.0}};
  AlarmBook book(settings, 2);
  std::vector<AlarmEvent> events(book.max_events(1));
  std::vector<double> earliest_s(settings.limits.size());
  std::size_t raised = 0, cleared = 0, by_kind[3] = {};

  test_support::start_counting();
  for (int k = 0; k < 2000; ++k) {
    // A limit approaching and receding over a 60-reading cycle, misfits in runs, the regime
    // moving with them, and readings with few and with many observations.
    const double phase = std::abs(30.0 - k % 60);
    for (double& t : earliest_s) t = phase * day_s;
    const int dof = k % 3 == 0 ? 100 : 2;
    const double nis = (k / 7) % 2 == 0 ? 8.0 * dof : 1.0 * dof;
    for (int point = 0; point < 2; ++point) {
      const PointAssessment assessment{.time_s = k * day_s,
                                       .earliest_time_to_limit_s = earliest_s,
                                       .regime = phase < 10 ? 2 : 1,
                                       .nis = nis,
                                       .dof = k % 5 == 0 ? 0 : dof};
      const std::size_t n = book.assess(point, assessment, events);
      for (std::size_t i = 0; i < n; ++i) {
        (events[i].raised ? raised : cleared) += 1;
        by_kind[static_cast<int>(events[i].kind)] += 1;
      }
    }
  }
  const long allocations = test_support::stop_counting();

  EXPECT_EQ(allocations, 0);
  EXPECT_GT(raised, 100u);
  EXPECT_GT(cleared, 100u);
  for (const std::size_t count : by_kind) EXPECT_GT(count, 50u);
  EXPECT_EQ(book.dropped(), 0u);
}

}  // namespace
}  // namespace suffusion::monitor
