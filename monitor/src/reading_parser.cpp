#include "suffusion/monitor/reading_parser.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <limits>
#include <span>
#include <stdexcept>
#include <system_error>

#include "suffusion/common/format.hpp"

namespace suffusion::monitor {

namespace {

constexpr double not_a_value = std::numeric_limits<double>::quiet_NaN();
constexpr int time_field_id = static_cast<int>(max_sensors);  // sensors are 0 .. max_sensors - 1
constexpr int no_field = -1;
// The one factor between units a unit mistake is taken to be (kPa for Pa, mm for m).
constexpr double unit_factor = 1000.0;

bool is_space(char c) { return c == ' ' || c == '\t'; }

std::string_view trim(std::string_view text) {
  while (!text.empty() && is_space(text.front())) text.remove_prefix(1);
  while (!text.empty() && is_space(text.back())) text.remove_suffix(1);
  return text;
}

// The detail of an outcome, written into the parser's buffer (cut at its end): no allocation.
class DetailText {
 public:
  explicit DetailText(std::span<char> buffer) : buffer_(buffer) {}
  DetailText& operator<<(std::string_view text) {
    const std::size_t n = std::min(text.size(), buffer_.size() - size_);
    std::copy_n(text.data(), n, buffer_.data() + size_);
    size_ += n;
    return *this;
  }
  DetailText& operator<<(std::size_t n) {
    const auto [end, error] = std::to_chars(buffer_.data() + size_, buffer_.data() + buffer_.size(), n);
    if (error == std::errc()) size_ = static_cast<std::size_t>(end - buffer_.data());
    return *this;
  }
  std::string_view view() const { return {buffer_.data(), size_}; }

 private:
  std::span<char> buffer_;
  std::size_t size_ = 0;
};

enum class Number { read, not_a_number, beyond_double };

// The whole of `text` as a decimal number (from_chars: no locale; "nan" and "inf" read as such).
Number read_number(std::string_view text, double& x) {
  const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), x);
  if (error == std::errc::result_out_of_range) return Number::beyond_double;  // 1e400, 1e-400
  if (error != std::errc() || end != text.data() + text.size()) return Number::not_a_number;
  return Number::read;
}

// A CSV cell as a number: a leading '+' is accepted too, as spreadsheets write it.
Number read_cell_number(std::string_view cell, double& x) {
  if (cell.size() > 1 && cell.front() == '+' && cell[1] != '-' && cell[1] != '+') cell.remove_prefix(1);
  return read_number(cell, x);
}

// A number read for `sensor` (of layout sensor `s`): its SI value when inside the range, else its
// problem.
void take_value(const SensorField& s, std::size_t sensor, double raw, Reading& out) {
  out.raw[sensor] = raw;
  const double si = raw * s.to_si;
  const auto inside = [&](double x) { return std::isfinite(x) && x >= s.min_si && x <= s.max_si; };
  if (!std::isfinite(raw)) {
    out.problem[sensor] = ValueProblem::not_finite;
  } else if (inside(si)) {
    out.problem[sensor] = ValueProblem::none;
    out.value_si[sensor] = si;
  } else if (inside(si * unit_factor) || inside(si / unit_factor)) {
    out.problem[sensor] = ValueProblem::unit_mistake;
  } else {
    out.problem[sensor] = ValueProblem::out_of_range;
  }
}

// The same for a number's text as read.
void take_number(const SensorField& s, std::size_t sensor, Number number, double raw, Reading& out) {
  if (number == Number::read) {
    take_value(s, sensor, raw, out);
  } else {
    out.problem[sensor] = number == Number::beyond_double ? ValueProblem::out_of_range : ValueProblem::not_a_number;
  }
}

// The cells of one CSV line, in order: trimmed; a cell in double quotes loses them (and may hold
// commas). A quote left open, or text after the closing quote, keeps the cell as it stands,
// quotes and all, so that it reads as no number and matches no field.
class CsvCells {
 public:
  explicit CsvCells(std::string_view line) : line_(line) {}

  bool next(std::string_view& cell) {
    if (done_) return false;
    while (at_ < line_.size() && is_space(line_[at_])) ++at_;
    std::size_t end = std::string_view::npos;
    if (at_ < line_.size() && line_[at_] == '"') {
      std::size_t close = at_ + 1;
      while (close < line_.size() && line_[close] != '"') ++close;
      end = line_.find(',', close);
      const bool closed = close < line_.size();
      if (closed && trim(line_.substr(close + 1, end - close - 1)).empty()) {
        cell = trim(line_.substr(at_ + 1, close - at_ - 1));
      } else {
        cell = trim(line_.substr(at_, end - at_));
      }
    } else {
      end = line_.find(',', at_);
      cell = trim(line_.substr(at_, end - at_));
    }
    done_ = end == std::string_view::npos;
    at_ = end + 1;
    return true;
  }

 private:
  std::string_view line_;
  std::size_t at_ = 0;
  bool done_ = false;
};

// A JSON value of a flat object.
struct JsonValue {
  enum Kind { number, string, boolean, null, nan, infinity, minus_infinity } kind;
  std::string_view text;  // a number's or bare word's text, a string's between its quotes
};

// A strict reader of one flat JSON object (RFC 8259), cursor at `at`; the bare NaN, Infinity and
// -Infinity that Python's json writes are read as values too.
class JsonCursor {
 public:
  explicit JsonCursor(std::string_view line) : line_(line) {}

  std::size_t at() const { return at_; }
  bool at_end() {
    skip_space();
    return at_ == line_.size();
  }
  bool eat(char c) {
    skip_space();
    if (at_ == line_.size() || line_[at_] != c) return false;
    ++at_;
    return true;
  }
  bool at_nested() {
    skip_space();
    return at_ < line_.size() && (line_[at_] == '{' || line_[at_] == '[');
  }

  // A string at the cursor: its text between the quotes, escapes decoded into `decoded` when it
  // has any (left empty when they do not fit: no field is that long). False: not a valid string.
  bool string(std::string_view& text, std::array<char, max_field_bytes>* decoded) {
    if (!eat('"')) return false;
    const std::size_t begin = at_;
    bool has_escapes = false;
    while (at_ < line_.size() && line_[at_] != '"') {
      const auto c = static_cast<unsigned char>(line_[at_]);
      if (c < 0x20) return false;  // control characters must be escaped
      if (c == '\\') {
        has_escapes = true;
        if (!skip_escape()) return false;
      } else {
        ++at_;
      }
    }
    if (at_ == line_.size()) return false;
    text = line_.substr(begin, at_ - begin);
    ++at_;
    if (has_escapes && decoded != nullptr) text = decode(text, *decoded);
    return true;
  }

  // A value that is not an object or an array. False: not valid JSON.
  bool value(JsonValue& v) {
    skip_space();
    if (at_ < line_.size() && line_[at_] == '"') {
      v.kind = JsonValue::string;
      return string(v.text, nullptr);
    }
    const std::size_t begin = at_;
    while (at_ < line_.size() && !is_space(line_[at_]) && line_[at_] != ',' && line_[at_] != '}') ++at_;
    v.text = line_.substr(begin, at_ - begin);
    if (v.text == "true" || v.text == "false") {
      v.kind = JsonValue::boolean;
    } else if (v.text == "null") {
      v.kind = JsonValue::null;
    } else if (v.text == "NaN") {
      v.kind = JsonValue::nan;
    } else if (v.text == "Infinity") {
      v.kind = JsonValue::infinity;
    } else if (v.text == "-Infinity") {
      v.kind = JsonValue::minus_infinity;
    } else {
      v.kind = JsonValue::number;
      return is_number(v.text);
    }
    return true;
  }

 private:
  void skip_space() {
    while (at_ < line_.size() && is_space(line_[at_])) ++at_;
  }

  static bool is_digit(char c) { return c >= '0' && c <= '9'; }
  static int hex_digit(char c) {
    if (is_digit(c)) return c - '0';
    if (c >= 'a' && c <= 'f') return c - 'a' + 10;
    if (c >= 'A' && c <= 'F') return c - 'A' + 10;
    return -1;
  }

  // The four hex digits at `text`, or -1.
  static long hex4(std::string_view text) {
    if (text.size() < 4) return -1;
    long code = 0;
    for (std::size_t k = 0; k < 4; ++k) {
      const int digit = hex_digit(text[k]);
      if (digit < 0) return -1;
      code = code * 16 + digit;
    }
    return code;
  }

  // -?(0|[1-9][0-9]*)(.[0-9]+)?([eE][+-]?[0-9]+)?
  static bool is_number(std::string_view t) {
    std::size_t k = 0;
    const auto digits = [&] {
      const std::size_t first = k;
      while (k < t.size() && is_digit(t[k])) ++k;
      return k > first;
    };
    if (k < t.size() && t[k] == '-') ++k;
    if (k < t.size() && t[k] == '0') {
      ++k;
    } else if (!digits()) {
      return false;
    }
    if (k < t.size() && t[k] == '.') {
      ++k;
      if (!digits()) return false;
    }
    if (k < t.size() && (t[k] == 'e' || t[k] == 'E')) {
      ++k;
      if (k < t.size() && (t[k] == '+' || t[k] == '-')) ++k;
      if (!digits()) return false;
    }
    return k == t.size();
  }

  bool skip_escape() {  // at a backslash
    if (at_ + 1 >= line_.size()) return false;
    const char c = line_[at_ + 1];
    const bool valid = c == 'u' ? hex4(line_.substr(at_ + 2)) >= 0 : escapes.find(c) != std::string_view::npos;
    if (valid) at_ += c == 'u' ? 6 : 2;
    return valid;
  }

  // `text` (valid, with escapes) decoded to UTF-8 in `out`; empty when it does not fit.
  static std::string_view decode(std::string_view text, std::array<char, max_field_bytes>& out) {
    std::size_t n = 0;
    const auto put = [&](long byte) {
      if (n < out.size()) out[n] = static_cast<char>(byte);
      ++n;
    };
    for (std::size_t k = 0; k < text.size();) {
      if (text[k] != '\\') {
        put(text[k++]);
        continue;
      }
      const char c = text[k + 1];
      if (c != 'u') {
        put(escaped[escapes.find(c)]);
        k += 2;
        continue;
      }
      long code = hex4(text.substr(k + 2));
      k += 6;
      const long low = text.substr(k, 2) == "\\u" ? hex4(text.substr(k + 2)) : -1;
      if (code >= 0xD800 && code < 0xDC00 && low >= 0xDC00 && low < 0xE000) {  // a surrogate pair
        code = 0x10000 + ((code - 0xD800) << 10) + (low - 0xDC00);
        k += 6;
      }
      if (code < 0x80) {
        put(code);
      } else if (code < 0x800) {
        put(0xC0 | (code >> 6));
        put(0x80 | (code & 0x3F));
      } else if (code < 0x10000) {
        put(0xE0 | (code >> 12));
        put(0x80 | ((code >> 6) & 0x3F));
        put(0x80 | (code & 0x3F));
      } else {
        put(0xF0 | (code >> 18));
        put(0x80 | ((code >> 12) & 0x3F));
        put(0x80 | ((code >> 6) & 0x3F));
        put(0x80 | (code & 0x3F));
      }
    }
    return n <= out.size() ? std::string_view(out.data(), n) : std::string_view();
  }

  // The escapes of one character after a backslash, and the characters they stand for.
  static constexpr std::string_view escapes = "\"\\/bfnrt", escaped = "\"\\/\b\f\n\r\t";

  std::string_view line_;
  std::size_t at_ = 0;
};

void check_field_name(const std::string& name, const std::string& what) {
  const auto refuse = [&](const std::string& why) {
    throw std::invalid_argument("ReadingLayout: " + what + " '" + printable(name) + "' " + why +
                                "; accepted: a CSV column name or JSON key of 1 to " +
                                std::to_string(max_field_bytes) +
                                " bytes, without commas, double quotes, control characters or surrounding spaces");
  };
  if (name.empty()) refuse("is empty");
  if (name.size() > max_field_bytes) refuse("has " + std::to_string(name.size()) + " bytes");
  if (trim(name) != name) refuse("has surrounding spaces");
  for (const char c : name) {
    if (c == ',' || c == '"' || static_cast<unsigned char>(c) < 0x20 || c == 0x7F) {
      refuse("holds " + printable(std::string_view(&c, 1)));
    }
  }
}

void check_factor(double factor, const std::string& what) {
  if (!std::isfinite(factor) || factor == 0.0) {
    throw std::invalid_argument("ReadingLayout: " + what + " = " + format_number(factor) +
                                "; accepted: a finite factor other than 0");
  }
}

ReadingLayout checked(ReadingLayout layout) {
  if (layout.sensors.size() > max_sensors) {
    throw std::invalid_argument("ReadingLayout: " + std::to_string(layout.sensors.size()) +
                                " sensors; accepted at most " + std::to_string(max_sensors));
  }
  check_field_name(layout.time_field, "time_field");
  if (!(layout.time_to_s > 0.0) || !std::isfinite(layout.time_to_s)) {
    throw std::invalid_argument("ReadingLayout: time_to_s = " + format_number(layout.time_to_s) +
                                "; accepted: a finite number of seconds per time unit above 0");
  }
  for (std::size_t k = 0; k < layout.sensors.size(); ++k) {
    const SensorField& s = layout.sensors[k];
    const std::string what = "sensor " + std::to_string(k) + " field";
    check_field_name(s.field, what);
    const std::string name = "sensor '" + printable(s.field) + "'";
    if (s.field == layout.time_field) {
      throw std::invalid_argument("ReadingLayout: " + name + " is also the time_field; accepted: a field of its own");
    }
    for (std::size_t j = 0; j < k; ++j) {
      if (layout.sensors[j].field == s.field) {
        throw std::invalid_argument("ReadingLayout: " + name + " is the field of sensors " + std::to_string(j) +
                                    " and " + std::to_string(k) + "; accepted: one sensor per field");
      }
    }
    check_factor(s.to_si, name + " to_si");
    if (std::isnan(s.min_si) || std::isnan(s.max_si) || s.min_si > s.max_si) {
      throw std::invalid_argument("ReadingLayout: " + name + " range [" + format_number(s.min_si) + ", " +
                                  format_number(s.max_si) + "]; accepted: min_si <= max_si, neither NaN");
    }
  }
  return layout;
}

}  // namespace

ReadingParser::ReadingParser(ReadingLayout layout) : layout_(checked(std::move(layout))) {}

LineOutcome ReadingParser::parse(std::string_view line, Reading& out) {
  if (line.size() > max_line_bytes) {
    DetailText text(detail_text_);
    text << line.size() << " bytes; accepted at most " << max_line_bytes;
    return {LineKind::refused, LineProblem::line_too_long, text.view()};
  }
  if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
  line = trim(line);
  if (line.empty() || line.front() == '#') return {LineKind::skipped, LineProblem::none, {}};
  return layout_.format == InputFormat::csv ? parse_csv(line, out) : parse_json(line, out);
}

LineOutcome ReadingParser::parse_csv(std::string_view line, Reading& out) {
  if (!column_field_.empty()) {
    const LineOutcome row = read_row(line, out);
    // A refused row naming the time's column is a header again (a file rotated or concatenated):
    // its columns from now on, or, when it is refused too, no columns until a good header.
    if (row.kind != LineKind::refused || !names_time_field(line)) return row;
  }
  const bool refused_before = header_refused_;
  std::string_view detail;
  const LineProblem problem = read_header(line, detail);
  header_refused_ = problem != LineProblem::none;
  if (!header_refused_) return {LineKind::header, LineProblem::none, {}};
  if (refused_before) return {LineKind::refused, LineProblem::no_header, {}};
  return {LineKind::refused, problem, detail};
}

// The header's columns replace column_field_ when it is good; a header refused leaves none.
LineProblem ReadingParser::read_header(std::string_view line, std::string_view& detail) {
  column_field_.clear();
  std::array<bool, max_sensors + 1> found{};  // per field id
  CsvCells cells(line);
  std::string_view cell;
  LineProblem problem = LineProblem::none;
  while (cells.next(cell) && problem == LineProblem::none) {
    const int field = field_of(cell);
    if (field != no_field && found[static_cast<std::size_t>(field)]) {
      problem = LineProblem::duplicate_column;
      detail = field_name(field);
    } else if (field != no_field) {
      found[static_cast<std::size_t>(field)] = true;
    }
    column_field_.push_back(static_cast<std::int8_t>(field));
  }
  for (int field = 0; problem == LineProblem::none && field <= time_field_id; ++field) {
    if (!field_name(field).empty() && !found[static_cast<std::size_t>(field)]) {
      problem = LineProblem::header_lacks_field;
      detail = field_name(field);
    }
  }
  if (problem != LineProblem::none) column_field_.clear();
  return problem;
}

bool ReadingParser::names_time_field(std::string_view line) const {
  CsvCells cells(line);
  std::string_view cell;
  while (cells.next(cell)) {
    if (cell == layout_.time_field) return true;
  }
  return false;
}

LineOutcome ReadingParser::read_row(std::string_view line, Reading& out) {
  clear(out, ValueProblem::none);
  CsvCells cells(line);
  std::string_view cell, time_text;
  std::size_t count = 0;
  while (cells.next(cell)) {
    if (count < column_field_.size()) {
      const int field = column_field_[count];
      if (field == time_field_id) {
        time_text = cell;
      } else if (field != no_field) {
        const auto sensor = static_cast<std::size_t>(field);
        double raw = not_a_value;
        const Number number = read_cell_number(cell, raw);
        if (cell.empty()) {
          out.problem[sensor] = ValueProblem::empty;
        } else {
          take_number(layout_.sensors[sensor], sensor, number, raw, out);
        }
      }
    }
    ++count;
  }
  if (count != column_field_.size()) {
    DetailText text(detail_text_);
    text << count << " cells; the header has " << column_field_.size();
    return {LineKind::refused, LineProblem::wrong_field_count, text.view()};
  }
  if (time_text.empty()) return {LineKind::refused, LineProblem::time_missing, layout_.time_field};
  double time_raw = not_a_value;
  if (read_cell_number(time_text, time_raw) != Number::read) {
    return {LineKind::refused, LineProblem::time_not_a_number, time_text};
  }
  return take_time(time_raw, time_text, out);
}

LineOutcome ReadingParser::parse_json(std::string_view line, Reading& out) {
  clear(out, ValueProblem::missing);
  JsonCursor in(line);
  if (!in.eat('{')) return refuse_json(in.at(), "expected '{'");
  std::array<bool, max_sensors + 1> seen{};  // per field id
  JsonValue time_value{JsonValue::null, {}};
  bool more = !in.eat('}');
  while (more) {
    std::string_view key;
    if (!in.string(key, &key_text_)) return refuse_json(in.at(), "expected a key in double quotes");
    if (!in.eat(':')) return refuse_json(in.at(), "expected ':'");
    if (in.at_nested()) return {LineKind::refused, LineProblem::nested_json, key};
    JsonValue value{};
    if (!in.value(value)) return refuse_json(in.at(), "expected a number, string, true, false or null");
    const int field = field_of(key);
    if (field != no_field) {
      if (seen[static_cast<std::size_t>(field)]) {
        return {LineKind::refused, LineProblem::duplicate_column, field_name(field)};
      }
      seen[static_cast<std::size_t>(field)] = true;
    }
    if (field == time_field_id) {
      time_value = value;
    } else if (field != no_field) {
      const auto sensor = static_cast<std::size_t>(field);
      const SensorField& s = layout_.sensors[sensor];
      double raw = not_a_value;
      switch (value.kind) {
        case JsonValue::null: break;  // missing, as cleared
        case JsonValue::string:
        case JsonValue::boolean: out.problem[sensor] = ValueProblem::not_a_number; break;
        case JsonValue::nan: take_value(s, sensor, not_a_value, out); break;
        case JsonValue::infinity: take_value(s, sensor, INFINITY, out); break;
        case JsonValue::minus_infinity: take_value(s, sensor, -INFINITY, out); break;
        case JsonValue::number: {
          const Number number = read_number(value.text, raw);
          take_number(s, sensor, number, raw, out);
          break;
        }
      }
    }
    if (!in.eat(',')) {
      if (!in.eat('}')) return refuse_json(in.at(), "expected ',' or '}'");
      more = false;
    }
  }
  if (!in.at_end()) return refuse_json(in.at(), "text after the object");
  if (time_value.kind == JsonValue::null) {
    return {LineKind::refused, LineProblem::time_missing, layout_.time_field};
  }
  double time_raw = not_a_value;
  if (time_value.kind != JsonValue::number || read_number(time_value.text, time_raw) != Number::read) {
    return {LineKind::refused, LineProblem::time_not_a_number, time_value.text};
  }
  return take_time(time_raw, time_value.text, out);
}

int ReadingParser::field_of(std::string_view name) const {
  if (name == layout_.time_field) return time_field_id;
  for (std::size_t k = 0; k < layout_.sensors.size(); ++k) {
    if (name == layout_.sensors[k].field) return static_cast<int>(k);
  }
  return no_field;
}

// Empty for a sensor id the layout has not.
std::string_view ReadingParser::field_name(int field) const {
  if (field == time_field_id) return layout_.time_field;
  const auto sensor = static_cast<std::size_t>(field);
  return sensor < layout_.sensors.size() ? std::string_view(layout_.sensors[sensor].field) : std::string_view();
}

void ReadingParser::clear(Reading& out, ValueProblem initial) const {
  out.time_s = not_a_value;
  for (std::size_t k = 0; k < layout_.sensors.size(); ++k) {
    out.value_si[k] = not_a_value;
    out.raw[k] = not_a_value;
    out.problem[k] = initial;
  }
}

LineOutcome ReadingParser::take_time(double raw, std::string_view text, Reading& out) const {
  out.time_s = raw * layout_.time_to_s;
  if (!std::isfinite(out.time_s)) return {LineKind::refused, LineProblem::time_not_a_number, text};
  return {LineKind::reading, LineProblem::none, {}};
}

LineOutcome ReadingParser::refuse_json(std::size_t at, std::string_view expected) {
  DetailText text(detail_text_);
  text << "byte " << at + 1 << ": " << expected;
  return {LineKind::refused, LineProblem::bad_json, text.view()};
}

const char* describe(ValueProblem problem) {
#define SUFFUSION_PROBLEM_TEXT(name, text) \
  case ValueProblem::name:                 \
    return text;
  switch (problem) { SUFFUSION_VALUE_PROBLEMS(SUFFUSION_PROBLEM_TEXT) }
#undef SUFFUSION_PROBLEM_TEXT
  return "an unknown value problem";
}

const char* describe(LineProblem problem) {
#define SUFFUSION_PROBLEM_TEXT(name, text) \
  case LineProblem::name:                  \
    return text;
  switch (problem) { SUFFUSION_LINE_PROBLEMS(SUFFUSION_PROBLEM_TEXT) }
#undef SUFFUSION_PROBLEM_TEXT
  return "an unknown line problem";
}

}  // namespace suffusion::monitor
