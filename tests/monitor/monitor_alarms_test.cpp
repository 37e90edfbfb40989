// The alarm rules of the monitor, each with its exact events: time to a limit (warning, then
// alarm, each after three readings in a row, once; cleared after three without), the innovation
// test against the central chi-square band (checked against closed forms, independent of GSL),
// regime changes, checkpoints, refused settings and assessments, dropped events, the lines.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include "suffusion/monitor/alarms.hpp"
#include "suffusion/monitor/chi_square.hpp"

namespace suffusion::monitor {
namespace {

constexpr double day_s = 86400.0;
constexpr double never = std::numeric_limits<double>::infinity();
constexpr double fits = 1.0;     // a NIS inside the 99 % band of 2 dof, [0.0100, 10.6]
constexpr double misfit = 31.2;  // above it

// A dam (point 0) with one limit: warning within 30 d, alarm within 14 d.
AlarmSettings dam_settings() {
  AlarmSettings settings;
  settings.limits = {
      {.point = 0, .quantity = 0, .warning_lead_s = 30 * day_s, .alarm_lead_s = 14 * day_s}};
  return settings;
}

// Daily readings of one point, each returning the events it caused.
class Readings {
 public:
  Readings(AlarmBook& book, int point) : book_(book), point_(point) {}

  std::vector<AlarmEvent> reading(std::vector<double> earliest_s, double nis = fits, int dof = 2,
                                  int regime = 1) {
    time_s_ += day_s;
    std::vector<AlarmEvent> events(book_.max_events(point_));
    const PointAssessment assessment{.time_s = time_s_,
                                     .earliest_time_to_limit_s = earliest_s,
                                     .regime = regime,
                                     .nis = nis,
                                     .dof = dof};
    events.resize(book_.assess(point_, assessment, events));
    return events;
  }
  // The earliest time to rule 0 in days, one reading each; the events of them all.
  std::vector<AlarmEvent> days_to_limit(std::vector<double> days) {
    std::vector<AlarmEvent> all;
    for (const double d : days) {
      for (const AlarmEvent& e : reading({d * day_s})) all.push_back(e);
    }
    return all;
  }
  double time_s() const { return time_s_; }

 private:
  AlarmBook& book_;
  int point_;
  double time_s_ = 0.0;
};

// Every field of `actual` against `expected`.
void expect_event(const AlarmEvent& actual, const AlarmEvent& expected) {
  EXPECT_EQ(actual.time_s, expected.time_s);
  EXPECT_EQ(actual.point, expected.point);
  EXPECT_EQ(actual.kind, expected.kind);
  EXPECT_EQ(actual.level, expected.level);
  EXPECT_EQ(actual.raised, expected.raised);
  EXPECT_EQ(actual.rule, expected.rule);
  EXPECT_EQ(actual.value, expected.value);
  EXPECT_EQ(actual.bound, expected.bound);
  EXPECT_EQ(actual.dof, expected.dof);
}

// An event of the dam's limit (rule 0): `earliest_s` its value, `lead_s` its bound.
AlarmEvent dam_limit(double time_s, AlarmLevel level, bool raised, double earliest_s,
                     double lead_s) {
  return {.time_s = time_s,
          .point = 0,
          .kind = AlarmKind::time_to_limit,
          .level = level,
          .raised = raised,
          .rule = 0,
          .value = earliest_s,
          .bound = lead_s,
          .dof = 0};
}

std::string refusal(const auto& call) {
  try {
    call();
  } catch (const std::invalid_argument& error) {
    return error.what();
  }
  return "(not refused)";
}

// --- time to a limit ---------------------------------------------------------------------------

TEST(AlarmLimits, ApproachingLimitWarnsThenAlarmsOnceEachAfterThreeReadings) {
  AlarmBook book(dam_settings(), 1);
  Readings readings(book, 0);
  // Within 30 d from the 3rd reading, within 14 d from the 6th.
  const auto events = readings.days_to_limit({40, 35, 29, 25, 20, 13, 10, 8, 5, 3, 2, 1});
  ASSERT_EQ(events.size(), 2u);
  expect_event(events[0], dam_limit(5 * day_s, AlarmLevel::warning, true, 20 * day_s, 30 * day_s));
  expect_event(events[1], dam_limit(8 * day_s, AlarmLevel::alarm, true, 8 * day_s, 14 * day_s));
  EXPECT_EQ(book.level(0, AlarmKind::time_to_limit, 0), AlarmLevel::alarm);
}

TEST(AlarmLimits, ReadingsInsideTheLeadButNotThreeInARowRaiseNothing) {
  AlarmBook book(dam_settings(), 1);
  Readings readings(book, 0);
  EXPECT_TRUE(readings.days_to_limit({40, 5, 40, 40, 5, 5, 40, 10, 10, 31, 1, 1, 35, 40}).empty());
  EXPECT_FALSE(book.active(0, AlarmKind::time_to_limit, 0));
}

TEST(AlarmLimits, StraightIntoTheAlarmLeadRaisesTheAlarmAlone) {
  AlarmBook book(dam_settings(), 1);
  Readings readings(book, 0);
  const auto events = readings.days_to_limit({40, 5, 4, 3});
  ASSERT_EQ(events.size(), 1u);
  expect_event(events[0], dam_limit(4 * day_s, AlarmLevel::alarm, true, 3 * day_s, 14 * day_s));
}

TEST(AlarmLimits, NotRepeatedWhileTheCauseHolds) {
  AlarmBook book(dam_settings(), 1);
  Readings readings(book, 0);
  std::vector<double> days(200, 10.0);
  EXPECT_EQ(readings.days_to_limit(days).size(), 1u);
  EXPECT_TRUE(book.active(0, AlarmKind::time_to_limit, 0));
}

TEST(AlarmLimits, AnAlarmHoldsBackInTheWarningLeadUntilItClears) {
  AlarmBook book(dam_settings(), 1);
  Readings readings(book, 0);
  ASSERT_EQ(readings.days_to_limit({5, 5, 5}).size(), 1u);
  EXPECT_TRUE(readings.days_to_limit({20, 20, 20, 20, 20}).empty());
  EXPECT_EQ(book.level(0, AlarmKind::time_to_limit, 0), AlarmLevel::alarm);
}

TEST(AlarmLimits, ClearedOnceAfterThreeReadingsBeyondTheWarningLead) {
  AlarmBook book(dam_settings(), 1);
  Readings readings(book, 0);
  ASSERT_EQ(readings.days_to_limit({5, 5, 5}).size(), 1u);
  // Two beyond, one back inside: the run starts again.
  EXPECT_TRUE(readings.days_to_limit({40, 40, 25, 40, 40}).empty());
  const auto cleared = readings.reading({never});
  ASSERT_EQ(cleared.size(), 1u);
  expect_event(cleared[0], dam_limit(9 * day_s, AlarmLevel::alarm, false, never, 30 * day_s));
  EXPECT_FALSE(book.active(0, AlarmKind::time_to_limit, 0));
  EXPECT_TRUE(readings.days_to_limit({40, 40, 40, 40}).empty());
  // Raised again from nothing: a warning first.
  const auto again = readings.days_to_limit({20, 20, 20});
  ASSERT_EQ(again.size(), 1u);
  EXPECT_EQ(again[0].level, AlarmLevel::warning);
}

TEST(AlarmLimits, OneConsecutiveReadingRaisesAndClearsAtOnce) {
  AlarmSettings settings = dam_settings();
  settings.consecutive = 1;
  AlarmBook book(settings, 1);
  Readings readings(book, 0);
  const auto events = readings.days_to_limit({20, 20, 5, 40});
  ASSERT_EQ(events.size(), 3u);
  expect_event(events[0], dam_limit(1 * day_s, AlarmLevel::warning, true, 20 * day_s, 30 * day_s));
  expect_event(events[1], dam_limit(3 * day_s, AlarmLevel::alarm, true, 5 * day_s, 14 * day_s));
  expect_event(events[2], dam_limit(4 * day_s, AlarmLevel::alarm, false, 40 * day_s, 30 * day_s));
}

TEST(AlarmLimits, AnAssessmentReadsOnlyItsPointsRules) {
  AlarmSettings settings = dam_settings();
  settings.limits.push_back(
      {.point = 1, .quantity = 2, .warning_lead_s = 10 * day_s, .alarm_lead_s = 0.0});
  AlarmBook book(settings, 2);
  Readings dam(book, 0);
  const double nan = std::numeric_limits<double>::quiet_NaN();
  for (int k = 0; k < 3; ++k) EXPECT_TRUE(dam.reading({40 * day_s, nan}).empty());
  Readings ring(book, 1);
  std::vector<AlarmEvent> events;
  for (int k = 0; k < 3; ++k) events = ring.reading({nan, -1.0});  // already reached
  ASSERT_EQ(events.size(), 1u);
  expect_event(events[0], {.time_s = 3 * day_s,
                           .point = 1,
                           .kind = AlarmKind::time_to_limit,
                           .level = AlarmLevel::alarm,
                           .raised = true,
                           .rule = 1,
                           .value = -1.0,
                           .bound = 0.0,
                           .dof = 0});
  EXPECT_FALSE(book.active(0, AlarmKind::time_to_limit, 0));
}

// --- the chi-square band -----------------------------------------------------------------------

// The chi-square distribution's upper tail for an even dof k = 2m in closed form (a Poisson sum:
// Q(x; 2m) = exp(-x/2) sum_{j<m} (x/2)^j / j!), and for dof 1 by erfc (chi-square(1) is Z^2).
double upper_tail(double x, int dof) {
  if (dof == 1) return std::erfc(std::sqrt(0.5 * x));
  double term = std::exp(-0.5 * x), sum = 0.0;
  for (int j = 0; j < dof / 2; ++j) {
    sum += term;
    term *= 0.5 * x / (j + 1);
  }
  return sum;
}

// The x with upper_tail(x) = q, by bisection.
double quantile_from_upper_tail(double q, int dof) {
  double low = 0.0, high = 10.0 * dof + 100.0;
  for (int i = 0; i < 200; ++i) {
    const double mid = 0.5 * (low + high);
    (upper_tail(mid, dof) > q ? low : high) = mid;
  }
  return 0.5 * (low + high);
}

TEST(ChiSquareBand, GslMatchesClosedFormsTo1e9AndPrintedTablesAt99Percent) {
  // Each end leaves 0.5 % outside: the 0.995 and 0.005 columns of printed chi-square tables,
  // for 1 dof 0.0000393 and 7.879 (6.635 is the one-sided 99 % quantile, not an end of the
  // central band), for 2 dof 0.0100 and 10.597 (exactly -2 ln 0.995 and -2 ln 0.005: chi-square(2)
  // is exponential), for 4 dof 0.207 and 14.860. Then to 1e-9 against the closed forms above.
  const ChiSquareBand one = chi_square_band(1, 0.99);
  EXPECT_NEAR(one.lower, 3.927e-5, 0.001e-5);
  EXPECT_NEAR(one.upper, 7.879, 0.001);
  const ChiSquareBand two = chi_square_band(2, 0.99);
  EXPECT_NEAR(two.lower, -2.0 * std::log(0.995), 1e-12);
  EXPECT_NEAR(two.upper, -2.0 * std::log(0.005), 1e-10);
  const ChiSquareBand four = chi_square_band(4, 0.99);
  EXPECT_NEAR(four.lower, 0.207, 0.0005);
  EXPECT_NEAR(four.upper, 14.860, 0.0005);
  for (const int dof : {1, 2, 4, 10, 64}) {
    const ChiSquareBand band = chi_square_band(dof, 0.99);
    EXPECT_NEAR(band.lower / quantile_from_upper_tail(0.995, dof), 1.0, 1e-9) << dof << " dof";
    EXPECT_NEAR(band.upper / quantile_from_upper_tail(0.005, dof), 1.0, 1e-9) << dof << " dof";
  }
}

TEST(ChiSquareBand, WilsonHilfertyAbove64DofWithinOnePartInAThousand) {
  for (const int dof : {66, 100, 200}) {
    const ChiSquareBand band = chi_square_band(dof, 0.99);
    EXPECT_NEAR(band.lower / quantile_from_upper_tail(0.995, dof), 1.0, 1e-3) << dof << " dof";
    EXPECT_NEAR(band.upper / quantile_from_upper_tail(0.005, dof), 1.0, 1e-3) << dof << " dof";
  }
}

TEST(ChiSquareBand, TheBookLooksUpTheSameBand) {
  AlarmSettings settings = dam_settings();
  settings.innovation_probability = 0.95;
  const AlarmBook book(settings, 1);
  for (const int dof : {1, 7, 64, 65, 300}) {
    const ChiSquareBand expected = chi_square_band(dof, 0.95);
    EXPECT_EQ(book.innovation_band(dof).lower, expected.lower) << dof;
    EXPECT_EQ(book.innovation_band(dof).upper, expected.upper) << dof;
  }
  EXPECT_THROW(book.innovation_band(0), std::invalid_argument);
  EXPECT_THROW(chi_square_band(2, 1.0), std::invalid_argument);
}

// --- innovation --------------------------------------------------------------------------------

TEST(AlarmInnovation, ThreeReadingsAboveTheBandWarnOnceAndThreeInsideClear) {
  AlarmBook book(dam_settings(), 1);
  Readings readings(book, 0);
  const double upper = chi_square_band(2, 0.99).upper;
  EXPECT_TRUE(readings.reading({never}, misfit).empty());
  EXPECT_TRUE(readings.reading({never}, misfit).empty());
  const auto raised = readings.reading({never}, misfit);
  ASSERT_EQ(raised.size(), 1u);
  expect_event(raised[0], {.time_s = 3 * day_s,
                           .point = 0,
                           .kind = AlarmKind::innovation,
                           .level = AlarmLevel::warning,
                           .raised = true,
                           .rule = -1,
                           .value = misfit,
                           .bound = upper,
                           .dof = 2});
  for (int k = 0; k < 10; ++k) EXPECT_TRUE(readings.reading({never}, misfit).empty());
  EXPECT_TRUE(readings.reading({never}, fits).empty());
  EXPECT_TRUE(readings.reading({never}, fits).empty());
  const auto cleared = readings.reading({never}, fits);
  ASSERT_EQ(cleared.size(), 1u);
  expect_event(cleared[0], {.time_s = 16 * day_s,
                            .point = 0,
                            .kind = AlarmKind::innovation,
                            .level = AlarmLevel::warning,
                            .raised = false,
                            .rule = -1,
                            .value = fits,
                            .bound = upper,
                            .dof = 2});
  EXPECT_FALSE(book.active(0, AlarmKind::innovation));
}

TEST(AlarmInnovation, BelowTheBandFailsToo) {
  AlarmBook book(dam_settings(), 1);
  Readings readings(book, 0);
  const double too_small = 0.001;  // below 0.0100 at 2 dof
  std::vector<AlarmEvent> events;
  for (int k = 0; k < 3; ++k) events = readings.reading({never}, too_small);
  ASSERT_EQ(events.size(), 1u);
  EXPECT_EQ(events[0].bound, chi_square_band(2, 0.99).lower);
}

TEST(AlarmInnovation, AReadingWithoutObservationsKeepsTheRun) {
  AlarmBook book(dam_settings(), 1);
  Readings readings(book, 0);
  const double nan = std::numeric_limits<double>::quiet_NaN();  // not read at dof 0
  EXPECT_TRUE(readings.reading({never}, misfit).empty());
  EXPECT_TRUE(readings.reading({never}, misfit).empty());
  for (int k = 0; k < 5; ++k) EXPECT_TRUE(readings.reading({never}, nan, 0).empty());
  EXPECT_EQ(readings.reading({never}, misfit).size(), 1u);
  // And towards clearing.
  EXPECT_TRUE(readings.reading({never}, fits).empty());
  EXPECT_TRUE(readings.reading({never}, nan, 0).empty());
  EXPECT_TRUE(readings.reading({never}, fits).empty());
  EXPECT_EQ(readings.reading({never}, fits).size(), 1u);
}

TEST(AlarmInnovation, OneFittingReadingBreaksTheRun) {
  AlarmBook book(dam_settings(), 1);
  Readings readings(book, 0);
  for (const double nis : {misfit, misfit, fits, misfit, misfit, fits}) {
    EXPECT_TRUE(readings.reading({never}, nis).empty()) << nis;
  }
}

TEST(AlarmInnovation, ManyObservationsUseTheApproximateBand) {
  AlarmBook book(dam_settings(), 1);
  Readings readings(book, 0);
  const ChiSquareBand band = chi_square_band(100, 0.99);  // about [67.3, 140.2]
  for (int k = 0; k < 3; ++k) EXPECT_TRUE(readings.reading({never}, 100.0, 100).empty());
  std::vector<AlarmEvent> events;
  for (int k = 0; k < 3; ++k) events = readings.reading({never}, 150.0, 100);
  ASSERT_EQ(events.size(), 1u);
  EXPECT_EQ(events[0].bound, band.upper);
  EXPECT_EQ(events[0].dof, 100);
}

// --- regime ------------------------------------------------------------------------------------

TEST(AlarmRegime, WorseIsAWarningBetterIsInfoNeitherRepeated) {
  AlarmBook book(dam_settings(), 1);
  Readings readings(book, 0);
  std::vector<AlarmEvent> events;
  for (const int regime :
       {2, 2, 1, 1, 1, 2, 2, 0}) {  // the first reading has nothing to change from
    for (const AlarmEvent& e : readings.reading({never}, fits, 2, regime)) events.push_back(e);
  }
  ASSERT_EQ(events.size(), 3u);
  const struct {
    double time_s;
    AlarmLevel level;
    double from, to;
  } expected[] = {{3 * day_s, AlarmLevel::info, 2, 1},
                  {6 * day_s, AlarmLevel::warning, 1, 2},
                  {8 * day_s, AlarmLevel::info, 2, 0}};
  for (int i = 0; i < 3; ++i) {
    expect_event(events[i], {.time_s = expected[i].time_s,
                             .point = 0,
                             .kind = AlarmKind::regime_change,
                             .level = expected[i].level,
                             .raised = true,
                             .rule = -1,
                             .value = expected[i].to,
                             .bound = expected[i].from,
                             .dof = 0});
  }
  EXPECT_FALSE(book.active(0, AlarmKind::regime_change));
}

TEST(AlarmRegime, NoEventsWhenSwitchedOff) {
  AlarmSettings settings = dam_settings();
  settings.regime_alarms = false;
  AlarmBook book(settings, 1);
  Readings readings(book, 0);
  for (const int regime : {0, 1, 2, 1})
    EXPECT_TRUE(readings.reading({never}, fits, 2, regime).empty());
}

// --- checkpoints -------------------------------------------------------------------------------

TEST(AlarmCheckpoint, ARestoredBookRepeatsNoAlarmAndKeepsItsRuns) {
  AlarmBook before(dam_settings(), 1);
  Readings readings(before, 0);
  ASSERT_EQ(readings.days_to_limit({5, 5, 5}).size(), 1u);  // the alarm, raised
  readings.reading({5 * day_s}, misfit);                    // an innovation run of 2
  readings.reading({5 * day_s}, misfit, 2, 2);              // and the regime now 2
  const std::vector<std::uint8_t> state = before.save();

  AlarmBook after(dam_settings(), 1);
  after.restore(state);
  EXPECT_EQ(after.save(), state);
  EXPECT_EQ(after.level(0, AlarmKind::time_to_limit, 0), AlarmLevel::alarm);
  std::vector<AlarmEvent> events(after.max_events(0));
  const double later_s = readings.time_s() + day_s;
  const std::vector<double> still_close = {4 * day_s};
  // Still close to the limit, still misfitting, the same regime: only the innovation's third.
  const std::size_t n = after.assess(0,
                                     {.time_s = later_s,
                                      .earliest_time_to_limit_s = still_close,
                                      .regime = 2,
                                      .nis = misfit,
                                      .dof = 2},
                                     events);
  ASSERT_EQ(n, 1u);
  EXPECT_EQ(events[0].kind, AlarmKind::innovation);
  // The last reading's time came along: an earlier one is refused.
  EXPECT_THROW(after.assess(0,
                            {.time_s = later_s,
                             .earliest_time_to_limit_s = still_close,
                             .regime = 2,
                             .nis = fits,
                             .dof = 2},
                            events),
               std::invalid_argument);
}

TEST(AlarmCheckpoint, AStateThatDoesNotFitIsRefusedAndChangesNothing) {
  AlarmBook book(dam_settings(), 1);
  Readings readings(book, 0);
  readings.days_to_limit({5, 5, 5});
  const std::vector<std::uint8_t> state = book.save();

  AlarmSettings moved = dam_settings();
  moved.limits.push_back({.point = 1, .quantity = 0, .warning_lead_s = day_s, .alarm_lead_s = 0.0});
  AlarmBook two_points(moved, 2);
  EXPECT_NE(refusal([&] { two_points.restore(state); }).find("saved for 1 points; this book has 2"),
            std::string::npos);
  moved.limits[1].point = 0;
  AlarmBook two_rules(moved, 1);
  EXPECT_NE(refusal([&] {
              two_rules.restore(state);
            }).find("saved for 1 limit rules; the settings have 2"),
            std::string::npos);

  // The same counts, rule 0 on point 1 instead.
  AlarmSettings other = dam_settings();
  other.limits[0].point = 1;
  AlarmBook other_point(other, 2);
  AlarmBook two_point_dam(dam_settings(), 2);
  EXPECT_NE(refusal([&] {
              other_point.restore(two_point_dam.save());
            }).find("limit rule 0 was of point 0; the settings put it on point 1"),
            std::string::npos);

  AlarmBook fresh(dam_settings(), 1);
  const std::vector<std::uint8_t> untouched = fresh.save();
  const auto refused = [&](std::vector<std::uint8_t> bytes, const std::string& says) {
    EXPECT_NE(refusal([&] { fresh.restore(bytes); }).find(says), std::string::npos) << says;
    EXPECT_EQ(fresh.save(), untouched);
  };
  refused({}, "0 bytes, shorter than the 20-byte header");
  refused(std::vector<std::uint8_t>(state.begin(), state.end() - 1),
          "bytes; 1 points and 1 limit rules take");
  std::vector<std::uint8_t> bytes = state;
  bytes[0] = 'X';
  refused(bytes, "not an alarm book's state");
  bytes = state;
  bytes[8] = 2;
  refused(bytes, "format version 2");
  bytes = state;
  bytes[state.size() - 13] = 3;  // rule 0's level
  refused(bytes, "limit rule 0 holds level 3; accepted: 0 to 2");
  bytes = state;
  bytes[state.size() - 4] = 1;  // rule 0's clearing run beside its run within the lead
  refused(bytes, "limit rule 0 holds runs that no readings give");
}

// --- refused input -----------------------------------------------------------------------------

TEST(AlarmSettingsErrors, EachNamesTheSettingAndItsValue) {
  const auto message = [](AlarmSettings settings, int points = 1) {
    return refusal([&] { AlarmBook book(settings, points); });
  };
  AlarmSettings s = dam_settings();
  s.limits[0].alarm_lead_s = 40 * day_s;
  EXPECT_EQ(message(s),
            "alarm settings: limits[0].alarm_lead_s is 3456000 s (40 d), above "
            "warning_lead_s = 2592000 s (30 d); accepted: 0 s to warning_lead_s");
  s = dam_settings();
  s.limits[0].alarm_lead_s = -1.0;
  EXPECT_EQ(message(s), "alarm settings: limits[0].alarm_lead_s is -1 s; accepted: 0 s or more");
  s = dam_settings();
  s.limits[0].warning_lead_s = never;
  EXPECT_EQ(message(s),
            "alarm settings: limits[0].warning_lead_s is inf s; accepted: a finite lead of "
            "0 s or more");
  for (const double p : {0.0, 1.0, std::nan("")}) {
    s = dam_settings();
    s.innovation_probability = p;
    EXPECT_NE(message(s).find("alarm settings: innovation_probability is"), std::string::npos) << p;
  }
  s = dam_settings();
  s.consecutive = 0;
  EXPECT_EQ(message(s), "alarm settings: consecutive is 0; accepted: 1 or more");
  s = dam_settings();
  s.limits.push_back({.point = 2, .quantity = 0, .warning_lead_s = day_s, .alarm_lead_s = 0.0});
  EXPECT_EQ(message(s, 2),
            "alarm settings: limits[1].point is 2; accepted: 0 to 1 (point_count 2)");
  s.limits[1] = {.point = 0, .quantity = -1, .warning_lead_s = day_s, .alarm_lead_s = 0.0};
  EXPECT_EQ(message(s), "alarm settings: limits[1].quantity is -1; accepted: 0 or more");
  EXPECT_EQ(message(dam_settings(), 0), "alarm settings: point_count is 0; accepted: 1 or more");
}

TEST(AlarmAssessmentErrors, EachIsRefusedAndChangesNothing) {
  AlarmBook book(dam_settings(), 1);
  Readings readings(book, 0);
  readings.days_to_limit({5, 5});  // two of three
  const std::vector<std::uint8_t> state = book.save();
  std::vector<AlarmEvent> events(4);
  const std::vector<double> close = {5 * day_s}, two = {5 * day_s, 5 * day_s};
  const std::vector<double> nan = {std::nan("")};
  const double t = 10 * day_s;
  const auto refused = [&](int point, const PointAssessment& a, const std::string& says) {
    EXPECT_EQ(refusal([&] { book.assess(point, a, events); }), says);
    EXPECT_EQ(book.save(), state);
  };
  refused(1, {.time_s = t, .earliest_time_to_limit_s = close, .regime = 1, .nis = fits, .dof = 2},
          "alarm assessment: point is 1; accepted: 0 to 0");
  refused(0,
          {.time_s = std::nan(""),
           .earliest_time_to_limit_s = close,
           .regime = 1,
           .nis = fits,
           .dof = 2},
          "alarm assessment of point 0: time_s is nan; accepted: a finite time");
  refused(
      0,
      {.time_s = 2 * day_s, .earliest_time_to_limit_s = close, .regime = 1, .nis = fits, .dof = 2},
      "alarm assessment of point 0: time_s is 172800 s, not after the point's last reading at "
      "172800 s");
  refused(0, {.time_s = t, .earliest_time_to_limit_s = two, .regime = 1, .nis = fits, .dof = 2},
          "alarm assessment of point 0: earliest_time_to_limit_s holds 2 times; the settings have "
          "1 limit rules");
  refused(0, {.time_s = t, .earliest_time_to_limit_s = nan, .regime = 1, .nis = fits, .dof = 2},
          "alarm assessment of point 0: earliest_time_to_limit_s[0] is nan; accepted: a time in s, "
          "INFINITY "
          "beyond the forecast horizon");
  refused(0, {.time_s = t, .earliest_time_to_limit_s = close, .regime = 1, .nis = fits, .dof = -1},
          "alarm assessment of point 0: dof is -1; accepted: 0 or more");
  refused(
      0, {.time_s = t, .earliest_time_to_limit_s = close, .regime = 1, .nis = -0.5, .dof = 2},
      "alarm assessment of point 0: nis is -0.5 with 2 dof; accepted: a finite value of 0 or more");
  EXPECT_THROW(book.active(0, AlarmKind::time_to_limit, 1), std::invalid_argument);
  EXPECT_THROW(book.active(0, AlarmKind::innovation, 0), std::invalid_argument);
  EXPECT_THROW(book.active(1, AlarmKind::innovation), std::invalid_argument);
}

// --- capacity ----------------------------------------------------------------------------------

TEST(AlarmEvents, BeyondTheCallersCapacityAreCountedInDropped) {
  AlarmSettings settings;
  for (int rule = 0; rule < 3; ++rule) {
    settings.limits.push_back(
        {.point = 0, .quantity = rule, .warning_lead_s = 30 * day_s, .alarm_lead_s = 14 * day_s});
  }
  AlarmBook book(settings, 1);
  EXPECT_EQ(book.max_events(0), 5u);
  std::vector<AlarmEvent> events(2);
  const std::vector<double> close = {day_s, day_s, day_s};
  std::size_t written = 0;
  for (int k = 1; k <= 3; ++k) {
    written = book.assess(0,
                          {.time_s = k * day_s,
                           .earliest_time_to_limit_s = close,
                           .regime = k,
                           .nis = misfit,
                           .dof = 2},
                          events);
  }
  // Three limits, the innovation and the regime at the third reading: the first two limits kept.
  EXPECT_EQ(written, 2u);
  EXPECT_EQ(events[0].rule, 0);
  EXPECT_EQ(events[1].rule, 1);
  EXPECT_EQ(book.dropped(), 3u);
  // The state moved all the same.
  EXPECT_TRUE(book.active(0, AlarmKind::time_to_limit, 2));
  EXPECT_TRUE(book.active(0, AlarmKind::innovation));
}

// --- lines -------------------------------------------------------------------------------------

TEST(AlarmDescribe, LinesOfEachKind) {
  AlarmBook book(dam_settings(), 1);
  const std::vector<std::string> points = {"dam"}, rules = {"crest settlement 20 mm"},
                                 regimes = {"none", "stable", "accelerating"};
  const AlarmNames names{.points = points, .rules = rules, .regimes = regimes};
  Readings readings(book, 0);
  const auto alarm = readings.days_to_limit({12.34, 12.34, 12.34});
  ASSERT_EQ(alarm.size(), 1u);
  EXPECT_EQ(book.describe(alarm[0], names),
            "ALARM dam: crest settlement 20 mm reached in 12.3 d (5 % quantile), within the 14 d "
            "lead for 3 readings");
  const auto cleared = readings.days_to_limit({never, never, never});
  ASSERT_EQ(cleared.size(), 1u);
  EXPECT_EQ(book.describe(cleared[0], names),
            "CLEARED ALARM dam: crest settlement 20 mm not reached within the forecast horizon, "
            "beyond the 30 d lead for 3 readings");

  const AlarmEvent base{.time_s = 0.0,
                        .point = 0,
                        .kind = AlarmKind::time_to_limit,
                        .level = AlarmLevel::warning,
                        .raised = true,
                        .rule = 0,
                        .value = 0.0,
                        .bound = 30 * day_s,
                        .dof = 0};
  AlarmEvent e = base;
  e.value = 5.5 * 3600.0;
  EXPECT_EQ(book.describe(e, names),
            "WARNING dam: crest settlement 20 mm reached in 5.5 h (5 % quantile), within the 30 d "
            "lead for 3 readings");
  e.value = -60.0;
  EXPECT_EQ(book.describe(e, names),
            "WARNING dam: crest settlement 20 mm may already be reached (5 % quantile), within the "
            "30 d lead for 3 readings");

  e = base;
  e.kind = AlarmKind::innovation;
  e.rule = -1;
  e.value = misfit;
  e.bound = chi_square_band(2, 0.99).upper;
  e.dof = 2;
  EXPECT_EQ(book.describe(e, names),
            "WARNING dam: the readings stopped fitting the model: NIS 31.2 above 10.6 "
            "(chi-square, 2 dof, 99 %) for 3 readings");
  e.value = 0.001;
  e.bound = chi_square_band(2, 0.99).lower;
  EXPECT_EQ(book.describe(e, names),
            "WARNING dam: the readings stopped fitting the model: NIS 0.001 below 0.01 "
            "(chi-square, 2 dof, 99 %) for 3 readings");
  e.raised = false;
  e.value = 1.2;
  EXPECT_EQ(book.describe(e, names),
            "CLEARED WARNING dam: the readings fit the model again: NIS 1.2 within 0.01 to 10.6 "
            "(chi-square, 2 dof, 99 %) for 3 readings");

  e = base;
  e.kind = AlarmKind::regime_change;
  e.rule = -1;
  e.value = 2;
  e.bound = 1;
  EXPECT_EQ(book.describe(e, names), "WARNING dam: regime changed from stable to accelerating");
  e.point = 3;
  e.level = AlarmLevel::info;
  e.value = 4;
  e.bound = 5;
  EXPECT_EQ(book.describe(e, names), "INFO point 3: regime changed from regime 5 to regime 4");
}

}  // namespace
}  // namespace suffusion::monitor
