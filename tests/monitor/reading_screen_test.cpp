// The reading screen: times that repeat or go back, gaps, stuck sensors, and its state carried
// through a checkpoint.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

#include "readings_test_layout.hpp"
#include "suffusion/monitor/reading_screen.hpp"

namespace {

using namespace suffusion::monitor;
using readings_test::day_s;
using readings_test::head;
using readings_test::pore;
using readings_test::settlement;

constexpr std::size_t sensor_count = 3;

Reading reading(double time_s, double head_m, double pore_Pa = 150e3, double settlement_m = 2.5e-3) {
  Reading r{};
  r.time_s = time_s;
  r.value_si[head] = head_m;
  r.value_si[pore] = pore_Pa;
  r.value_si[settlement] = settlement_m;
  r.problem.fill(ValueProblem::none);
  return r;
}

std::string settings_error(std::size_t sensors, ScreenSettings settings) {
  try {
    ReadingScreen screen(sensors, settings);
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "accepted";
}

TEST(ReadingScreen, AnEqualTimeIsADuplicateAnEarlierOneOutOfOrderAndNeitherChangesTheState) {
  ReadingScreen screen(sensor_count, {});
  EXPECT_EQ(screen.last_time_s(), -INFINITY);
  ScreenOutcome o = screen.screen(reading(10.0, 3.0));
  EXPECT_TRUE(o.take);
  EXPECT_EQ(o.reading_problem, ScreenProblem::none);
  EXPECT_FALSE(o.gap);
  const ReadingScreen::State before = screen.state();

  o = screen.screen(reading(10.0, 4.0));
  EXPECT_FALSE(o.take);
  EXPECT_EQ(o.reading_problem, ScreenProblem::duplicate);
  o = screen.screen(reading(9.0, 4.0));
  EXPECT_FALSE(o.take);
  EXPECT_EQ(o.reading_problem, ScreenProblem::out_of_order);
  o = screen.screen(reading(std::numeric_limits<double>::quiet_NaN(), 4.0));
  EXPECT_FALSE(o.take);
  EXPECT_EQ(o.reading_problem, ScreenProblem::out_of_order);

  EXPECT_EQ(screen.last_time_s(), 10.0);
  EXPECT_EQ(screen.state().last_value[head], before.last_value[head]);
  EXPECT_EQ(screen.state().repeats[head], 1);
  o = screen.screen(reading(11.0, 4.0));
  EXPECT_TRUE(o.take);
  EXPECT_EQ(screen.last_time_s(), 11.0);
}

TEST(ReadingScreen, ATimeSinceTheLastTakenReadingOverGapSIsAGapOfThatLength) {
  ReadingScreen screen(sensor_count, {.gap_s = 2 * day_s});
  EXPECT_FALSE(screen.screen(reading(0.0, 3.0)).gap);  // the first reading follows nothing
  EXPECT_FALSE(screen.screen(reading(2 * day_s, 3.1)).gap);  // exactly gap_s is no gap
  screen.screen(reading(1 * day_s, 3.2));  // refused: the gap is measured from the taken one
  const ScreenOutcome o = screen.screen(reading(5 * day_s, 3.3));
  EXPECT_TRUE(o.take);
  EXPECT_TRUE(o.gap);
  EXPECT_EQ(o.gap_s, 3 * day_s);
  const ScreenOutcome next = screen.screen(reading(6 * day_s, 3.4));
  EXPECT_FALSE(next.gap);
  EXPECT_EQ(next.gap_s, 0.0);
}

TEST(ReadingScreen, AValueRepeatedStuckCountTimesIsStuckUntilItChanges) {
  ReadingScreen screen(sensor_count, {.stuck_count = 3});
  double t_s = 0.0;
  // The head frozen at 3.0; the pore pressure and settlement move.
  for (int k = 1; k <= 5; ++k) {
    const ScreenOutcome o = screen.screen(reading(t_s += 60.0, 3.0, 150e3 + k, 2.5e-3 + 1e-6 * k));
    EXPECT_EQ(o.stuck[head], k >= 3) << "reading " << k;
    EXPECT_EQ(o.reading_problem, k >= 3 ? ScreenProblem::stuck : ScreenProblem::none);
    EXPECT_FALSE(o.stuck[pore]);
    EXPECT_FALSE(o.stuck[settlement]);
    EXPECT_TRUE(o.take);
  }
  EXPECT_EQ(screen.state().repeats[head], 3);  // saturated at stuck_count
  ScreenOutcome o = screen.screen(reading(t_s += 60.0, 3.0 + 1e-12));  // un-stuck by any change
  EXPECT_FALSE(o.stuck[head]);
  EXPECT_EQ(o.reading_problem, ScreenProblem::none);
  o = screen.screen(reading(t_s += 60.0, 3.0 + 1e-12));
  EXPECT_FALSE(o.stuck[head]);  // two in a row: not yet
  // -0.0 and 0.0 differ bit for bit: a sign flip of a zero is a change.
  screen.screen(reading(t_s += 60.0, 0.0));
  screen.screen(reading(t_s += 60.0, 0.0));
  EXPECT_FALSE(screen.screen(reading(t_s += 60.0, -0.0)).stuck[head]);
}

TEST(ReadingScreen, RefusedValuesNeitherContinueNorBreakARun) {
  ReadingScreen screen(sensor_count, {.stuck_count = 3});
  screen.screen(reading(1.0, 3.0));
  screen.screen(reading(2.0, 3.0));
  Reading missing = reading(3.0, NAN);
  missing.problem[head] = ValueProblem::missing;
  EXPECT_FALSE(screen.screen(missing).stuck[head]);
  EXPECT_EQ(screen.state().repeats[head], 2);
  EXPECT_TRUE(screen.screen(reading(4.0, 3.0)).stuck[head]);
}

TEST(ReadingScreen, StateRestoredIntoAFreshScreenContinuesTheSameRunAndTime) {
  ReadingScreen first(sensor_count, {.gap_s = 100.0, .stuck_count = 4});
  first.screen(reading(10.0, 3.0));
  first.screen(reading(20.0, 3.0));
  first.screen(reading(30.0, 3.0));
  const ReadingScreen::State checkpoint = first.state();
  EXPECT_EQ(checkpoint.last_time_s, 30.0);
  EXPECT_EQ(checkpoint.last_value[head], 3.0);
  EXPECT_EQ(checkpoint.repeats[head], 3);
  EXPECT_EQ(checkpoint.repeats[pore], 3);

  ReadingScreen resumed(sensor_count, {.gap_s = 100.0, .stuck_count = 4});
  resumed.restore(checkpoint);
  EXPECT_EQ(resumed.last_time_s(), 30.0);
  EXPECT_EQ(resumed.screen(reading(30.0, 3.0)).reading_problem, ScreenProblem::duplicate);
  const ScreenOutcome o = resumed.screen(reading(200.0, 3.0, 151e3));
  EXPECT_TRUE(o.stuck[head]);   // the fourth 3.0 in a row
  EXPECT_FALSE(o.stuck[pore]);  // changed
  EXPECT_TRUE(o.gap);
  EXPECT_EQ(o.gap_s, 170.0);
  const ReadingScreen::State after = resumed.state();
  EXPECT_EQ(after.repeats[pore], 1);
  EXPECT_EQ(after.last_value[pore], 151e3);
}

TEST(ReadingScreen, SettingsAndStatesOutsideTheirRangeAreRefusedNamingThem) {
  EXPECT_EQ(settings_error(65, {}), "ReadingScreen: 65 sensors; accepted at most 64");
  EXPECT_EQ(settings_error(3, {.gap_s = 0.0}),
            "ReadingScreen: gap_s = 0 s; accepted: above 0 (INFINITY: no gap check)");
  EXPECT_EQ(settings_error(3, {.gap_s = NAN}),
            "ReadingScreen: gap_s = nan s; accepted: above 0 (INFINITY: no gap check)");
  EXPECT_EQ(settings_error(3, {.stuck_count = 1}),
            "ReadingScreen: stuck_count = 1; accepted: at least 2 equal values in a row");
  EXPECT_EQ(settings_error(64, {}), "accepted");

  ReadingScreen screen(sensor_count, {});
  ReadingScreen::State state = screen.state();
  state.repeats[2] = -1;
  try {
    screen.restore(state);
    FAIL() << "a negative repeat count was restored";
  } catch (const std::invalid_argument& e) {
    EXPECT_STREQ(e.what(), "ReadingScreen::restore: repeats of sensor 2 = -1; accepted: 0 or more");
  }
  state.repeats[2] = 0;
  state.last_time_s = NAN;
  EXPECT_THROW(screen.restore(state), std::invalid_argument);
  EXPECT_EQ(screen.last_time_s(), -INFINITY);  // a refused state changes nothing
}

}  // namespace
