// The hydraulic-gradient schedules: levels of the Chang & Zhang laboratory schedule (thesis
// §6.4.1) and linear interpolation between breakpoints, exact to rounding (1e-12).
#include <gtest/gtest.h>

#include "suffusion/predictor/gradient_schedule.hpp"

namespace suffusion {
namespace {

constexpr double minute = 60.0;

TEST(GradientSchedule, ChangZhangLevelsAndRamps) {
  const auto s = GradientSchedule::chang_zhang(10 * minute, 2 * minute, 150 * minute);
  // Levels held after each ramp: +0.15 to 1.0 (the seventh step stops at 1.0), +0.25 to 2.0,
  // then +0.5.
  const double expected[] = {0.15, 0.30, 0.45, 0.60, 0.75, 0.90, 1.00, 1.25,
                             1.50, 1.75, 2.00, 2.50, 3.00, 3.50, 4.00};
  for (int k = 0; k < 15; ++k) {
    EXPECT_NEAR(s.at((10.0 * k + 5.0) * minute), expected[k], 1e-12) << "stage " << k;
  }
  EXPECT_NEAR(s.at(1 * minute), 0.075, 1e-12);          // half-way up the first ramp
  EXPECT_NEAR(s.at(11 * minute), 0.225, 1e-12);         // half-way from 0.15 to 0.30
  EXPECT_DOUBLE_EQ(s.at(0.0), 0.0);
  EXPECT_DOUBLE_EQ(s.at(-5.0), 0.0);
  EXPECT_EQ(s.breakpoints().size(), 30u);
}

TEST(GradientSchedule, ZeroRampIsAJumpWithRightLimit) {
  const auto s = GradientSchedule::from_stages({0.0, 100.0}, {1.0, 3.0}, 0.0);
  EXPECT_DOUBLE_EQ(s.at(99.999), 1.0);
  EXPECT_DOUBLE_EQ(s.at(100.0), 3.0);
  EXPECT_DOUBLE_EQ(s.at(1e9), 3.0);
}

TEST(GradientSchedule, ConstantHoldsFromZero) {
  const auto s = GradientSchedule::constant(4.0);
  EXPECT_DOUBLE_EQ(s.at(0.0), 4.0);
  EXPECT_DOUBLE_EQ(s.at(1e6), 4.0);
}

TEST(GradientSchedule, OverlappingStagesAreRejected) {
  EXPECT_THROW(GradientSchedule::from_stages({0.0, 10.0}, {1.0, 2.0}, 10.0), std::invalid_argument);
  EXPECT_THROW(GradientSchedule::from_stages({0.0}, {1.0, 2.0}, 1.0), std::invalid_argument);
  EXPECT_THROW(GradientSchedule({{1.0, 0.0}, {0.5, 1.0}}), std::invalid_argument);
}

// The non-throwing checks behind those rejections (the form a build without exceptions uses)
// name the problem, and the exception carries the same text.
TEST(GradientSchedule, ChecksNameTheRejectedValue) {
  const ParameterCheck overlap = GradientSchedule::check_stages({0.0, 10.0}, {1.0, 2.0}, 10.0);
  ASSERT_TRUE(overlap);
  EXPECT_STREQ(overlap->parameter, "gradient schedule stage start");
  EXPECT_EQ(overlap->value, 10.0);
  EXPECT_TRUE(GradientSchedule::check_stages({0.0}, {1.0, 2.0}, 1.0));
  EXPECT_FALSE(GradientSchedule::check_stages({0.0, 100.0}, {1.0, 3.0}, 0.0));

  const ParameterCheck earlier = GradientSchedule::check({{1.0, 0.0}, {0.5, 1.0}});
  ASSERT_TRUE(earlier);
  EXPECT_EQ(earlier->value, 0.5);
  EXPECT_FALSE(GradientSchedule::check({{0.0, 0.0}, {0.0, 1.0}}));  // a jump
  try {
    GradientSchedule({{1.0, 0.0}, {0.5, 1.0}});
    ADD_FAILURE() << "no exception";
  } catch (const std::invalid_argument& error) {
    EXPECT_STREQ(error.what(), "parameter gradient schedule breakpoint time = 0.5: accepted >= the "
                               "time of the breakpoint before it");
  }
}

}  // namespace
}  // namespace suffusion

namespace suffusion {
namespace {

// The times and gradients thesis §3.3.1 quotes for sample T4-D3-CP50-1 lie on the schedule.
TEST(GradientSchedule, CfdDemStagedMatchesTheThesisTimes) {
  const GradientSchedule s = GradientSchedule::cfd_dem_staged(0.5);
  EXPECT_NEAR(s.at(0.0), 0.1, 1e-12);
  EXPECT_NEAR(s.at(1.3), 0.36, 1e-12);
  EXPECT_NEAR(s.at(5.2), 1.82, 1e-12);
  EXPECT_NEAR(s.at(10.7), 7.2, 1e-12);
  EXPECT_NEAR(s.at(20.0), 10.0, 1e-12);
  EXPECT_NEAR(GradientSchedule::cfd_dem_staged(0.05).at(0.52), 1.82, 1e-12);  // scaled in time
}

}  // namespace
}  // namespace suffusion
