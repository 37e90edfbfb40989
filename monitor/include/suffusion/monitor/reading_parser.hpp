// One line of a sensor-reading stream -> one reading: a time and a value per configured sensor,
// each checked on its own, so that one bad cell refuses that sensor's value and keeps the others.
// Two formats: CSV (a header naming the columns, then one row per reading) and JSON lines (one
// flat object per line). A layout names the fields and their units once; values leave in SI.
// parse() allocates nothing once a CSV header is read: it runs on the monitor's reading path.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

namespace suffusion::monitor {

enum class InputFormat { csv, json_lines };

struct SensorField {  // one configured sensor
  std::string field;  // CSV column name (header) or JSON key
  double to_si;       // SI value = file value * to_si (mm -> m: 1e-3)
  double min_si;      // the physical range in SI; a value outside it is refused
  double max_si;
};

inline constexpr std::size_t max_sensors = 64;
inline constexpr std::size_t max_field_bytes = 128;      // the longest field name of a layout
inline constexpr std::size_t max_line_bytes = 64 << 10;  // 64 KiB; a longer line is refused

struct ReadingLayout {
  InputFormat format;
  std::string time_field;  // column or key of the reading time
  double time_to_s;        // seconds per unit of the time field (days: 86400)
  std::vector<SensorField> sensors;  // at most max_sensors
};

// Every problem once: its name and the text describe() gives.
#define SUFFUSION_VALUE_PROBLEMS(X)                                                         \
  X(none, "valid")                                                                          \
  X(missing, "no value: the JSON key is absent or null")                                   \
  X(empty, "an empty cell")                                                                 \
  X(not_a_number, "not a number (accepted: a decimal number such as 3.25 or -1.5e-3)")      \
  X(not_finite, "not a finite number (nan or inf)")                                         \
  X(out_of_range, "outside the sensor's range")                                             \
  X(unit_mistake, "outside the sensor's range, and inside it if multiplied or divided by "  \
                  "1000: a value in the wrong unit (kPa for Pa, mm for m)?")

#define SUFFUSION_LINE_PROBLEMS(X)                                                                 \
  X(none, "none")                                                                                  \
  X(no_header, "no CSV header yet: the first line must name the time and every sensor's column")   \
  X(header_lacks_field, "the CSV header lacks a configured column")                                \
  X(duplicate_column, "a configured column or key appears twice")                                  \
  X(wrong_field_count, "the row's number of cells differs from the header's")                      \
  X(bad_json, "not a JSON object on one line")                                                     \
  X(nested_json, "a nested object or array (accepted: one flat object of numbers, strings, "       \
                 "true, false, null)")                                                             \
  X(time_missing, "the time is missing")                                                           \
  X(time_not_a_number, "the time is not a finite number")                                          \
  X(line_too_long, "the line is longer than 64 KiB")

#define SUFFUSION_PROBLEM_NAME(name, text) name,
enum class ValueProblem : std::uint8_t { SUFFUSION_VALUE_PROBLEMS(SUFFUSION_PROBLEM_NAME) };
enum class LineProblem : std::uint8_t { SUFFUSION_LINE_PROBLEMS(SUFFUSION_PROBLEM_NAME) };
#undef SUFFUSION_PROBLEM_NAME

struct Reading {
  double time_s;
  std::array<double, max_sensors> value_si;       // valid where problem == none, else NaN
  std::array<ValueProblem, max_sensors> problem;  // per sensor, in the layout's order
  std::array<double, max_sensors> raw;            // the value as read (file units), for messages;
                                                  // NaN where there was no number
};

enum class LineKind { reading, header, skipped, refused };

struct LineOutcome {
  LineKind kind;
  LineProblem problem;      // none unless refused
  std::string_view detail;  // what was wrong (a field's name, the cell counts, a JSON position);
                            // points into the parser (valid until its next parse) or the line
};

class ReadingParser {
 public:
  // Throws std::invalid_argument naming the problem: more than max_sensors sensors, a field
  // name empty, over max_field_bytes, with a comma, double quote, control character or
  // surrounding spaces, or named twice; a factor not finite or 0; a range with NaN or min > max.
  explicit ReadingParser(ReadingLayout layout);

  // Blank lines and lines starting with '#' are skipped; a trailing '\r' is dropped.
  // CSV: the first other line is the header; a header that lacks a field or names one twice is
  // refused, and so is every later line (as no_header) until a good header comes. A header
  // coming again later (a refused row naming the time's column: a rotated or concatenated file)
  // takes the place of the first, or, when it is refused, leaves no header.
  // `out` holds the reading only when the outcome's kind is reading.
  LineOutcome parse(std::string_view line, Reading& out);

  const ReadingLayout& layout() const { return layout_; }

 private:
  LineOutcome parse_csv(std::string_view line, Reading& out);
  LineOutcome parse_json(std::string_view line, Reading& out);
  LineProblem read_header(std::string_view line, std::string_view& detail);
  bool names_time_field(std::string_view line) const;
  LineOutcome read_row(std::string_view line, Reading& out);
  int field_of(std::string_view name) const;
  std::string_view field_name(int field) const;
  void clear(Reading& out, ValueProblem initial) const;
  LineOutcome take_time(double raw, std::string_view text, Reading& out) const;
  LineOutcome refuse_json(std::size_t at, std::string_view expected);

  ReadingLayout layout_;
  std::vector<std::int8_t> column_field_;  // per CSV header column: its field, or no_field
  bool header_refused_ = false;
  std::array<char, max_field_bytes> key_text_{};  // a JSON key with its escapes decoded
  std::array<char, 96> detail_text_{};           // the detail of the last outcome, when made
};

const char* describe(ValueProblem problem);
const char* describe(LineProblem problem);

}  // namespace suffusion::monitor
