#include "suffusion/predictor/gradient_schedule.hpp"

#include <algorithm>
#include <cstdlib>
#include <stdexcept>
#include <utility>

namespace suffusion {
namespace {

// Where the build has exceptions the rejection is one; without them (the embedded build) it
// aborts, as the standard library does there.
void reject(const ParameterCheck& problem) {
  if (!problem) return;
#if __cpp_exceptions
  char message[256];
  format_problem(*problem, message, sizeof message);
  throw std::invalid_argument(message);
#else
  std::abort();
#endif
}

}  // namespace

GradientSchedule::GradientSchedule(std::vector<GradientBreakpoint> breakpoints)
    : breakpoints_(std::move(breakpoints)) {
  reject(check(breakpoints_));
}

ParameterCheck GradientSchedule::check(const std::vector<GradientBreakpoint>& breakpoints) {
  for (std::size_t k = 1; k < breakpoints.size(); ++k) {
    if (breakpoints[k].time_s < breakpoints[k - 1].time_s) {
      return ParameterProblem{"gradient schedule breakpoint time", breakpoints[k].time_s,
                              ">= the time of the breakpoint before it"};
    }
  }
  return std::nullopt;
}

ParameterCheck GradientSchedule::check_stages(const std::vector<double>& start_s,
                                              const std::vector<double>& level, double ramp_s) {
  if (start_s.size() != level.size()) {
    return ParameterProblem{"gradient schedule level count", static_cast<double>(level.size()),
                            "as many as stage starts"};
  }
  for (std::size_t k = 1; k < start_s.size(); ++k) {
    if (start_s[k] - start_s[k - 1] <= ramp_s) {
      return ParameterProblem{"gradient schedule stage start", start_s[k],
                              "later than the ramp of the stage before it ends"};
    }
  }
  return std::nullopt;
}

GradientSchedule GradientSchedule::from_stages(const std::vector<double>& start_s,
                                               const std::vector<double>& level, double ramp_s) {
  reject(check_stages(start_s, level, ramp_s));
  std::vector<GradientBreakpoint> points;
  double previous = 0.0;
  for (std::size_t k = 0; k < start_s.size(); ++k) {
    points.push_back({start_s[k], previous});
    points.push_back({start_s[k] + ramp_s, level[k]});
    previous = level[k];
  }
  return GradientSchedule(std::move(points));
}

GradientSchedule GradientSchedule::chang_zhang(double stage_s, double ramp_s, double end_s) {
  std::vector<double> starts;
  std::vector<double> levels;
  double level = 0.0;
  for (int stage = 0; stage * stage_s < end_s; ++stage) {
    const double start = stage * stage_s;
    const double step = level < 1.0 ? 0.15 : level < 2.0 ? 0.25 : 0.5;
    const double cap = level < 1.0 ? 1.0 : level < 2.0 ? 2.0 : level + step;
    level = std::min(level + step, cap);
    starts.push_back(start);
    levels.push_back(level);
  }
  return from_stages(starts, levels, ramp_s);
}

GradientSchedule GradientSchedule::cfd_dem_staged(double stage_s) {
  // The rates 0.1, 0.15, 0.3, 0.5 per stage from i = 0.1 at t = 0: i reaches 0.5 after 4
  // stages, 1.1 after 8, 2.0 after 11 and 10 after 27.
  return GradientSchedule({{0.0, 0.1}, {4.0 * stage_s, 0.5}, {8.0 * stage_s, 1.1}, {11.0 * stage_s, 2.0},
                           {27.0 * stage_s, 10.0}});
}

GradientSchedule GradientSchedule::constant(double gradient) {
  return GradientSchedule({{0.0, gradient}});
}

double GradientSchedule::at(double time_s) const {
  // The first breakpoint later than time_s; the one before it holds the right limit.
  const auto after = std::upper_bound(
      breakpoints_.begin(), breakpoints_.end(), time_s,
      [](double t, const GradientBreakpoint& p) { return t < p.time_s; });
  if (after == breakpoints_.begin()) return 0.0;
  const GradientBreakpoint& left = *(after - 1);
  if (after == breakpoints_.end()) return left.gradient;
  const double span = after->time_s - left.time_s;
  return left.gradient + (after->gradient - left.gradient) * (time_s - left.time_s) / span;
}

}  // namespace suffusion
