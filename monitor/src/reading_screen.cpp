#include "suffusion/monitor/reading_screen.hpp"

#include <algorithm>
#include <bit>
#include <cstdint>
#include <limits>
#include <stdexcept>
#include <string>

#include "suffusion/common/format.hpp"

namespace suffusion::monitor {

ReadingScreen::ReadingScreen(std::size_t sensor_count, ScreenSettings settings)
    : sensor_count_(sensor_count), settings_(settings) {
  if (sensor_count > max_sensors) {
    throw std::invalid_argument("ReadingScreen: " + std::to_string(sensor_count) + " sensors; accepted at most " +
                                std::to_string(max_sensors));
  }
  if (!(settings.gap_s > 0.0)) {
    throw std::invalid_argument("ReadingScreen: gap_s = " + format_number(settings.gap_s) +
                                " s; accepted: above 0 (INFINITY: no gap check)");
  }
  if (settings.stuck_count < 2) {
    throw std::invalid_argument("ReadingScreen: stuck_count = " + std::to_string(settings.stuck_count) +
                                "; accepted: at least 2 equal values in a row");
  }
  state_.last_time_s = -INFINITY;
  state_.last_value.fill(std::numeric_limits<double>::quiet_NaN());
  state_.repeats.fill(0);
}

ScreenOutcome ReadingScreen::screen(const Reading& r) {
  ScreenOutcome outcome{false, ScreenProblem::none, false, 0.0, {}};
  if (!(r.time_s > state_.last_time_s)) {
    outcome.reading_problem = r.time_s == state_.last_time_s ? ScreenProblem::duplicate : ScreenProblem::out_of_order;
    return outcome;
  }
  outcome.take = true;
  const double since_s = r.time_s - state_.last_time_s;  // INFINITY for the first reading
  if (std::isfinite(state_.last_time_s) && since_s > settings_.gap_s) {
    outcome.gap = true;
    outcome.gap_s = since_s;
  }
  state_.last_time_s = r.time_s;
  for (std::size_t k = 0; k < sensor_count_; ++k) {
    if (r.problem[k] != ValueProblem::none) continue;
    int& repeats = state_.repeats[k];
    const bool same_bits =
        std::bit_cast<std::uint64_t>(r.value_si[k]) == std::bit_cast<std::uint64_t>(state_.last_value[k]);
    if (repeats > 0 && same_bits) {
      repeats = std::min(repeats + 1, settings_.stuck_count);  // saturated: a run never overflows
    } else {
      state_.last_value[k] = r.value_si[k];
      repeats = 1;
    }
    outcome.stuck[k] = repeats >= settings_.stuck_count;
    if (outcome.stuck[k]) outcome.reading_problem = ScreenProblem::stuck;
  }
  return outcome;
}

void ReadingScreen::restore(const State& state) {
  if (std::isnan(state.last_time_s)) {
    throw std::invalid_argument("ReadingScreen::restore: last_time_s is NaN; accepted: a time, or -INFINITY for none");
  }
  for (std::size_t k = 0; k < max_sensors; ++k) {
    if (state.repeats[k] < 0) {
      throw std::invalid_argument("ReadingScreen::restore: repeats of sensor " + std::to_string(k) + " = " +
                                  std::to_string(state.repeats[k]) + "; accepted: 0 or more");
    }
  }
  state_ = state;
}

}  // namespace suffusion::monitor
