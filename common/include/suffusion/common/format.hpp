// Number and duration formatting shared by messages, summaries and progress lines.
#pragma once

#include <string>
#include <string_view>

namespace suffusion {

// Shortest text that reads back to the same double ("50", "0.35", "7.5e-05").
std::string format_number(double x);

// Fixed-point text with `digits` decimals ("0.35" for (0.349, 2)).
std::string format_fixed(double x, int digits);

// `text` with its control characters escaped (\n, \t, \r, \0, \xNN; DEL too), so that text
// from a file reaches a terminal as characters, never as commands, and a NUL does not cut it.
std::string printable(std::string_view text);

// A duration as "45 s", "12 min 05 s" or "3 h 20 min"; "?" for a negative or non-finite one.
std::string format_duration(double seconds);

}  // namespace suffusion
