// Checks across the readings of one stream, which a single line cannot show: time going back or
// repeating, a gap since the last reading, and a sensor stuck at one value (a frozen logger
// channel repeats its last value bit for bit). Its state is plain data, for checkpoints.
// screen() allocates nothing.
#pragma once

#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>

#include "suffusion/monitor/reading_parser.hpp"

namespace suffusion::monitor {

enum class ScreenProblem : std::uint8_t { none, out_of_order, duplicate, stuck };

struct ScreenSettings {
  double gap_s = INFINITY;  // a longer time since the last taken reading is a gap (above 0)
  int stuck_count = 5;      // this many equal consecutive values of a sensor = stuck (at least 2)
};

struct ScreenOutcome {
  bool take;                      // false: the whole reading refused (out_of_order or duplicate)
  ScreenProblem reading_problem;  // out_of_order or duplicate when refused; stuck when taken
                                  // with a sensor stuck; else none
  bool gap;                       // the time since the last taken reading is over settings.gap_s
  double gap_s;                   // that time when gap, else 0
  std::array<bool, max_sensors> stuck;  // sensors excluded because stuck (of a taken reading)
};

class ReadingScreen {
 public:
  // Throws std::invalid_argument naming the setting: sensor_count over max_sensors, gap_s not
  // above 0, stuck_count below 2.
  ReadingScreen(std::size_t sensor_count, ScreenSettings settings);

  // A reading at a time <= the last taken one (or NaN) is refused: duplicate at an equal time,
  // out_of_order when earlier. A taken reading updates the state. A sensor whose valid value
  // repeats bit for bit stuck_count times in a row is stuck until its value changes; its
  // refused values (problem != none) neither continue nor break the run.
  ScreenOutcome screen(const Reading& r);

  double last_time_s() const { return state_.last_time_s; }  // -INFINITY before any

  // The state, to checkpoint and restore.
  struct State {
    double last_time_s;
    std::array<double, max_sensors> last_value;  // the last valid value per sensor (SI)
    std::array<int, max_sensors> repeats;        // how many times in a row it came (0: none yet)
  };
  State state() const { return state_; }
  // Throws std::invalid_argument for a NaN time or a negative repeat count.
  void restore(const State& state);

 private:
  std::size_t sensor_count_;
  ScreenSettings settings_;
  State state_;
};

}  // namespace suffusion::monitor
