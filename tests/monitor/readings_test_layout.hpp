// The layout of the monitor's reading tests: a piezometer (head, m), a pore pressure logged in
// kPa, a settlement logged in mm, and the time in days.
#pragma once

#include "suffusion/monitor/reading_parser.hpp"

namespace readings_test {

inline constexpr std::size_t head = 0, pore = 1, settlement = 2;  // the sensors, in layout order
inline constexpr double day_s = 86400.0;

inline suffusion::monitor::ReadingLayout piezometer_layout(suffusion::monitor::InputFormat format) {
  return {format,
          "time_d",
          day_s,
          {{"head_m", 1.0, 0.0, 100.0}, {"pore_kPa", 1e3, 0.0, 2e6}, {"settlement_mm", 1e-3, -0.5, 0.5}}};
}

}  // namespace readings_test
