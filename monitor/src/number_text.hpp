// Numbers in the monitor's messages and alarm lines (private to monitor/src).
#pragma once

#include <cstdio>
#include <string>

namespace suffusion::monitor {

// `x` to `significant` digits, the shorter of fixed and exponent notation ("31.2", "3.93e-05").
inline std::string number_text(double x, int significant = 6) {
  char text[32];
  std::snprintf(text, sizeof text, "%.*g", significant, x);
  return text;
}

}  // namespace suffusion::monitor
