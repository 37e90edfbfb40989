// Fuzz target: the monitor's reading input (suffusion/monitor/reading_parser.hpp,
// reading_screen.hpp). The input's first byte chooses the format ('j': JSON lines, any other:
// CSV); the rest, split at '\n', goes line by line through a ReadingParser of four sensors and a
// ReadingScreen. Every outcome is one of the documented kinds with its problem; a taken reading
// has a finite time later than the last taken one, and every value marked valid is finite and
// inside its sensor's range; nothing crashes, traps on undefined behaviour or leaks.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string_view>

#include "suffusion/monitor/reading_parser.hpp"
#include "suffusion/monitor/reading_screen.hpp"

namespace {

using namespace suffusion::monitor;

ReadingLayout fuzz_layout(InputFormat format) {
  return {format,
          "t",
          86400.0,
          {{"head", 1.0, 0.0, 100.0},
           {"p_kPa", 1e3, -1e5, 2e6},
           {"s_mm", 1e-3, -0.5, 0.5},
           {"\xce\x94", 1.0, -INFINITY, INFINITY}}};  // "Δ": keys with escapes, an unbounded range
}

void check(const ReadingParser& parser, std::string_view line, const LineOutcome& outcome) {
  const bool refused = outcome.kind == LineKind::refused;
  if (refused != (outcome.problem != LineProblem::none)) std::abort();
  if (outcome.kind == LineKind::header && parser.layout().format != InputFormat::csv) std::abort();
  if (outcome.detail.size() > line.size() + 96) std::abort();  // a field, the line, or its buffer
  if (line.size() > max_line_bytes && outcome.problem != LineProblem::line_too_long) std::abort();
}

void check(const ReadingLayout& layout, const Reading& r, double last_taken_s) {
  if (!std::isfinite(r.time_s) || !(r.time_s > last_taken_s)) std::abort();
  for (std::size_t k = 0; k < layout.sensors.size(); ++k) {
    const SensorField& s = layout.sensors[k];
    const double v = r.value_si[k];
    if (r.problem[k] == ValueProblem::none) {
      if (!std::isfinite(v) || v < s.min_si || v > s.max_si || v != r.raw[k] * s.to_si) std::abort();
    } else if (!std::isnan(v)) {
      std::abort();
    }
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  std::string_view input(reinterpret_cast<const char*>(data), size);
  const InputFormat format = !input.empty() && input.front() == 'j' ? InputFormat::json_lines : InputFormat::csv;
  if (!input.empty()) input.remove_prefix(1);
  ReadingParser parser(fuzz_layout(format));
  ReadingScreen screen(parser.layout().sensors.size(), {.gap_s = 86400.0, .stuck_count = 3});
  Reading r;
  while (!input.empty()) {
    const std::size_t end = input.find('\n');
    const std::string_view line = input.substr(0, end);
    input.remove_prefix(end == std::string_view::npos ? input.size() : end + 1);
    const LineOutcome outcome = parser.parse(line, r);
    check(parser, line, outcome);
    if (outcome.kind != LineKind::reading) continue;
    const double last_taken_s = screen.last_time_s();
    const ScreenOutcome screened = screen.screen(r);
    if (screened.take != (screened.reading_problem != ScreenProblem::out_of_order &&
                          screened.reading_problem != ScreenProblem::duplicate)) {
      std::abort();
    }
    if (!screened.take) continue;
    check(parser.layout(), r, last_taken_s);
    if (screen.last_time_s() != r.time_s) std::abort();
    if (screened.gap && !(screened.gap_s > 86400.0)) std::abort();
    screen.restore(screen.state());  // a state the screen made is accepted back
  }
  return 0;
}
