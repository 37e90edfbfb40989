#include "suffusion/monitor/alarms.hpp"

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdio>
#include <numeric>
#include <stdexcept>
#include <utility>

#include "number_text.hpp"

namespace suffusion::monitor {
namespace {

constexpr double day_s = 86400.0;

// A duration in the largest unit it fills, to 0.1 of it: "12.3 d", "14 d", "5.5 h", "40 s".
std::string duration_text(double seconds) {
  struct Unit {
    double seconds;
    const char* name;
  };
  constexpr Unit units[] = {{day_s, "d"}, {3600.0, "h"}, {60.0, "min"}, {1.0, "s"}};
  const Unit* unit = std::find_if(std::begin(units), std::end(units) - 1,
                                  [&](const Unit& u) { return std::abs(seconds) >= u.seconds; });
  char text[32];
  std::snprintf(text, sizeof text, "%.1f", seconds / unit->seconds);
  std::string number = text;
  if (number.ends_with(".0")) number.resize(number.size() - 2);
  return number + " " + unit->name;
}

// Seconds as given, with the readable duration beside those of a minute or more, for the
// messages of bad input.
std::string seconds_text(double seconds) {
  const std::string given = number_text(seconds, 10) + " s";
  return std::isfinite(seconds) && std::abs(seconds) >= 60.0
             ? given + " (" + duration_text(seconds) + ")"
             : given;
}

std::string name_of(std::span<const std::string> names, int index, const char* kind) {
  if (index >= 0 && static_cast<std::size_t>(index) < names.size()) return names[index];
  return std::string(kind) + " " + std::to_string(index);
}

const char* level_word(AlarmLevel level) {
  switch (level) {
    case AlarmLevel::info:
      return "INFO";
    case AlarmLevel::warning:
      return "WARNING";
    case AlarmLevel::alarm:
      return "ALARM";
  }
  return "?";
}

void check_settings(const AlarmSettings& settings, int point_count) {
  const auto refuse = [](const std::string& what) {
    throw std::invalid_argument("alarm settings: " + what);
  };
  if (point_count < 1) {
    refuse("point_count is " + std::to_string(point_count) + "; accepted: 1 or more");
  }
  const double p = settings.innovation_probability;
  if (!(p > 0.0 && p < 1.0)) {
    refuse("innovation_probability is " + number_text(p) + "; accepted: 0 < p < 1");
  }
  if (settings.consecutive < 1) {
    refuse("consecutive is " + std::to_string(settings.consecutive) + "; accepted: 1 or more");
  }
  for (std::size_t i = 0; i < settings.limits.size(); ++i) {
    const LimitRule& rule = settings.limits[i];
    const std::string name = "limits[" + std::to_string(i) + "].";
    if (rule.point < 0 || rule.point >= point_count) {
      refuse(name + "point is " + std::to_string(rule.point) + "; accepted: 0 to " +
             std::to_string(point_count - 1) + " (point_count " + std::to_string(point_count) +
             ")");
    }
    if (rule.quantity < 0) {
      refuse(name + "quantity is " + std::to_string(rule.quantity) + "; accepted: 0 or more");
    }
    if (!(rule.alarm_lead_s >= 0.0)) {
      refuse(name + "alarm_lead_s is " + seconds_text(rule.alarm_lead_s) +
             "; accepted: 0 s or more");
    }
    if (!(rule.warning_lead_s >= 0.0 && std::isfinite(rule.warning_lead_s))) {
      refuse(name + "warning_lead_s is " + seconds_text(rule.warning_lead_s) +
             "; accepted: a finite lead of 0 s or more");
    }
    if (rule.alarm_lead_s > rule.warning_lead_s) {
      refuse(name + "alarm_lead_s is " + seconds_text(rule.alarm_lead_s) +
             ", above warning_lead_s = " + seconds_text(rule.warning_lead_s) +
             "; accepted: 0 s to warning_lead_s");
    }
  }
}

// The checkpoint bytes: little-endian fixed-width fields, so that a state saved on one machine
// restores on another.
constexpr char state_mark[8] = {'S', 'F', 'A', 'L', 'A', 'R', 'M', 'S'};
constexpr std::uint32_t state_version = 1;
constexpr std::size_t header_bytes = sizeof state_mark + 3 * 4;  // mark, version, points, rules
constexpr std::size_t held_bytes = 1 + 3 * 4;                    // level, three runs
constexpr std::size_t point_bytes = 1 + 8 + 4 + held_bytes;      // seen, time, regime, innovation

class ByteWriter {
 public:
  explicit ByteWriter(std::vector<std::uint8_t>& out) : out_(out) {}
  void u8(std::uint8_t x) { out_.push_back(x); }
  void u32(std::uint32_t x) { little_endian(x, 4); }
  void u64(std::uint64_t x) { little_endian(x, 8); }
  void f64(double x) { u64(std::bit_cast<std::uint64_t>(x)); }

 private:
  void little_endian(std::uint64_t x, int bytes) {
    for (int b = 0; b < bytes; ++b) out_.push_back(static_cast<std::uint8_t>(x >> (8 * b)));
  }
  std::vector<std::uint8_t>& out_;
};

// Reads a span whose size the caller has checked.
class ByteReader {
 public:
  explicit ByteReader(std::span<const std::uint8_t> in) : in_(in) {}
  std::uint8_t u8() { return in_[at_++]; }
  std::uint32_t u32() { return static_cast<std::uint32_t>(little_endian(4)); }
  std::uint64_t u64() { return little_endian(8); }
  double f64() { return std::bit_cast<double>(u64()); }

 private:
  std::uint64_t little_endian(int bytes) {
    std::uint64_t x = 0;
    for (int b = 0; b < bytes; ++b) x |= std::uint64_t{in_[at_++]} << (8 * b);
    return x;
  }
  std::span<const std::uint8_t> in_;
  std::size_t at_ = 0;
};

}  // namespace

AlarmBook::AlarmBook(AlarmSettings settings, int point_count) : settings_(std::move(settings)) {
  check_settings(settings_, point_count);
  points_.resize(point_count);
  limits_.resize(settings_.limits.size());
  // The rules grouped by point, in index order within a point (a counting sort).
  first_rule_.assign(point_count + 1, 0);
  for (const LimitRule& rule : settings_.limits) ++first_rule_[rule.point + 1];
  std::partial_sum(first_rule_.begin(), first_rule_.end(), first_rule_.begin());
  rules_by_point_.resize(settings_.limits.size());
  std::vector<std::size_t> next(first_rule_.begin(), first_rule_.end() - 1);
  for (std::size_t i = 0; i < settings_.limits.size(); ++i) {
    rules_by_point_[next[settings_.limits[i].point]++] = static_cast<int>(i);
  }
  for (int dof = 1; dof <= chi_square_exact_max_dof; ++dof) {
    bands_[dof - 1] = chi_square_band(dof, settings_.innovation_probability);
  }
}

std::span<const int> AlarmBook::rules_of(int point) const {
  return std::span<const int>(rules_by_point_)
      .subspan(first_rule_[point], first_rule_[point + 1] - first_rule_[point]);
}

std::size_t AlarmBook::max_events(int point) const {
  if (point < 0 || static_cast<std::size_t>(point) >= points_.size()) {
    throw std::invalid_argument("alarm book: point " + std::to_string(point) + " of " +
                                std::to_string(points_.size()));
  }
  return rules_of(point).size() + 2;
}

ChiSquareBand AlarmBook::innovation_band(int dof) const {
  if (dof >= 1 && dof <= chi_square_exact_max_dof) return bands_[dof - 1];
  return chi_square_band(dof, settings_.innovation_probability);
}

AlarmLevel AlarmBook::level_of(Cause held) {
  return held == Cause::alarm ? AlarmLevel::alarm : AlarmLevel::warning;
}

AlarmBook::Step AlarmBook::step(Held& held, Cause cause, std::uint32_t consecutive) {
  // Saturating at `consecutive`: a longer run decides nothing more.
  const auto advance = [consecutive](std::uint32_t& run, bool on) {
    run = on ? std::min(run, consecutive - 1) + 1 : 0;
  };
  advance(held.run_warning, cause != Cause::none);
  advance(held.run_alarm, cause == Cause::alarm);
  advance(held.run_clear, cause == Cause::none);
  const Cause due = held.run_alarm >= consecutive     ? Cause::alarm
                    : held.run_warning >= consecutive ? Cause::warning
                                                      : Cause::none;
  if (due > held.level) {
    held.level = due;
    return {Change::raised, due};
  }
  if (held.level != Cause::none && held.run_clear >= consecutive) {
    return {Change::cleared, std::exchange(held.level, Cause::none)};
  }
  return {Change::none, held.level};
}

void AlarmBook::check(int point, const PointAssessment& assessment) const {
  if (point < 0 || static_cast<std::size_t>(point) >= points_.size()) {
    throw std::invalid_argument("alarm assessment: point is " + std::to_string(point) +
                                "; accepted: 0 to " + std::to_string(points_.size() - 1));
  }
  // The message is made only on a fault: assess() allocates nothing otherwise.
  const auto refuse = [point](const std::string& what) {
    throw std::invalid_argument("alarm assessment of point " + std::to_string(point) + ": " + what);
  };
  const PointState& state = points_[point];
  if (!std::isfinite(assessment.time_s)) {
    refuse("time_s is " + number_text(assessment.time_s) + "; accepted: a finite time");
  }
  if (state.seen && !(assessment.time_s > state.last_time_s)) {
    refuse("time_s is " + number_text(assessment.time_s) +
           " s, not after the point's last reading at " + number_text(state.last_time_s) + " s");
  }
  if (assessment.earliest_time_to_limit_s.size() != settings_.limits.size()) {
    refuse("earliest_time_to_limit_s holds " +
           std::to_string(assessment.earliest_time_to_limit_s.size()) +
           " times; the settings have " + std::to_string(settings_.limits.size()) + " limit rules");
  }
  for (const int rule : rules_of(point)) {
    if (std::isnan(assessment.earliest_time_to_limit_s[rule])) {
      refuse("earliest_time_to_limit_s[" + std::to_string(rule) +
             "] is nan; accepted: a time in s, INFINITY beyond the forecast horizon");
    }
  }
  if (assessment.dof < 0) {
    refuse("dof is " + std::to_string(assessment.dof) + "; accepted: 0 or more");
  }
  if (assessment.dof > 0 && !(assessment.nis >= 0.0 && std::isfinite(assessment.nis))) {
    refuse("nis is " + number_text(assessment.nis) + " with " + std::to_string(assessment.dof) +
           " dof; accepted: a finite value of 0 or more");
  }
}

std::size_t AlarmBook::assess(int point, const PointAssessment& assessment,
                              std::span<AlarmEvent> events) {
  check(point, assessment);
  std::size_t written = 0;
  const auto emit = [&](const AlarmEvent& event) {
    if (written < events.size()) {
      events[written++] = event;
    } else {
      ++dropped_;
    }
  };
  const auto consecutive = static_cast<std::uint32_t>(settings_.consecutive);

  for (const int rule : rules_of(point)) {
    const LimitRule& limit = settings_.limits[rule];
    const double earliest_s = assessment.earliest_time_to_limit_s[rule];
    const Cause cause = earliest_s <= limit.alarm_lead_s     ? Cause::alarm
                        : earliest_s <= limit.warning_lead_s ? Cause::warning
                                                             : Cause::none;
    const Step result = step(limits_[rule], cause, consecutive);
    if (result.change == Change::none) continue;
    const bool raised = result.change == Change::raised;
    emit({.time_s = assessment.time_s,
          .point = point,
          .kind = AlarmKind::time_to_limit,
          .level = level_of(result.level),
          .raised = raised,
          .rule = rule,
          .value = earliest_s,
          .bound =
              raised && result.level == Cause::alarm ? limit.alarm_lead_s : limit.warning_lead_s,
          .dof = 0});
  }

  PointState& state = points_[point];
  if (assessment.dof > 0) {  // dof 0: no test, the runs kept as they are
    const ChiSquareBand band = innovation_band(assessment.dof);
    const bool below = assessment.nis < band.lower;
    const Cause cause = below || assessment.nis > band.upper ? Cause::warning : Cause::none;
    const Step result = step(state.innovation, cause, consecutive);
    if (result.change != Change::none) {
      const bool raised = result.change == Change::raised;
      emit({.time_s = assessment.time_s,
            .point = point,
            .kind = AlarmKind::innovation,
            .level = level_of(result.level),
            .raised = raised,
            .rule = -1,
            .value = assessment.nis,
            .bound = raised && below ? band.lower : band.upper,
            .dof = assessment.dof});
    }
  }

  if (settings_.regime_alarms && state.seen && assessment.regime != state.regime) {
    emit({.time_s = assessment.time_s,
          .point = point,
          .kind = AlarmKind::regime_change,
          .level = assessment.regime > state.regime ? AlarmLevel::warning : AlarmLevel::info,
          .raised = true,
          .rule = -1,
          .value = static_cast<double>(assessment.regime),
          .bound = static_cast<double>(state.regime),
          .dof = 0});
  }
  state.seen = true;
  state.last_time_s = assessment.time_s;
  state.regime = assessment.regime;
  return written;
}

std::optional<AlarmLevel> AlarmBook::level(int point, AlarmKind kind, int rule) const {
  const auto refuse = [&](const std::string& what) {
    throw std::invalid_argument("alarm book: point " + std::to_string(point) + ", rule " +
                                std::to_string(rule) + ": " + what);
  };
  if (point < 0 || static_cast<std::size_t>(point) >= points_.size()) {
    refuse("no such point; accepted: 0 to " + std::to_string(points_.size() - 1));
  }
  if (kind != AlarmKind::time_to_limit && rule != -1) refuse("only a limit alarm has a rule");
  Cause held = Cause::none;
  switch (kind) {
    case AlarmKind::time_to_limit:
      if (rule < 0 || static_cast<std::size_t>(rule) >= limits_.size() ||
          settings_.limits[rule].point != point) {
        refuse("not a limit rule of this point");
      }
      held = limits_[rule].level;
      break;
    case AlarmKind::innovation:
      held = points_[point].innovation.level;
      break;
    case AlarmKind::regime_change:  // an event, never held
      break;
  }
  if (held == Cause::none) return std::nullopt;
  return level_of(held);
}

bool AlarmBook::active(int point, AlarmKind kind, int rule) const {
  return level(point, kind, rule).has_value();
}

std::vector<std::uint8_t> AlarmBook::save() const {
  std::vector<std::uint8_t> bytes;
  bytes.reserve(header_bytes + 4 * limits_.size() + 8 + point_bytes * points_.size() +
                held_bytes * limits_.size());
  ByteWriter out(bytes);
  for (const char c : state_mark) out.u8(static_cast<std::uint8_t>(c));
  out.u32(state_version);
  out.u32(static_cast<std::uint32_t>(points_.size()));
  out.u32(static_cast<std::uint32_t>(limits_.size()));
  for (const LimitRule& rule : settings_.limits) out.u32(static_cast<std::uint32_t>(rule.point));
  out.u64(dropped_);
  const auto write_held = [&](const Held& held) {
    out.u8(static_cast<std::uint8_t>(held.level));
    out.u32(held.run_warning);
    out.u32(held.run_alarm);
    out.u32(held.run_clear);
  };
  for (const PointState& point : points_) {
    out.u8(point.seen ? 1 : 0);
    out.f64(point.last_time_s);
    out.u32(static_cast<std::uint32_t>(point.regime));
    write_held(point.innovation);
  }
  for (const Held& held : limits_) write_held(held);
  return bytes;
}

void AlarmBook::restore(std::span<const std::uint8_t> state) {
  const auto refuse = [](const std::string& what) {
    throw std::invalid_argument("alarm state: " + what);
  };
  if (state.size() < header_bytes) {
    refuse(std::to_string(state.size()) + " bytes, shorter than the " +
           std::to_string(header_bytes) + "-byte header");
  }
  ByteReader in(state);
  for (const char c : state_mark) {
    if (in.u8() != static_cast<std::uint8_t>(c))
      refuse("not an alarm book's state (no SFALARMS mark)");
  }
  if (const std::uint32_t version = in.u32(); version != state_version) {
    refuse("format version " + std::to_string(version) + "; this build reads " +
           std::to_string(state_version));
  }
  if (const std::uint32_t points = in.u32(); points != points_.size()) {
    refuse("saved for " + std::to_string(points) + " points; this book has " +
           std::to_string(points_.size()));
  }
  if (const std::uint32_t rules = in.u32(); rules != limits_.size()) {
    refuse("saved for " + std::to_string(rules) + " limit rules; the settings have " +
           std::to_string(limits_.size()));
  }
  const std::size_t expected = header_bytes + 4 * limits_.size() + 8 +
                               point_bytes * points_.size() + held_bytes * limits_.size();
  if (state.size() != expected) {
    refuse(std::to_string(state.size()) + " bytes; " + std::to_string(points_.size()) +
           " points and " + std::to_string(limits_.size()) + " limit rules take " +
           std::to_string(expected));
  }
  for (std::size_t i = 0; i < limits_.size(); ++i) {
    if (const std::uint32_t point = in.u32();
        point != static_cast<std::uint32_t>(settings_.limits[i].point)) {
      refuse("limit rule " + std::to_string(i) + " was of point " + std::to_string(point) +
             "; the settings put it on point " + std::to_string(settings_.limits[i].point));
    }
  }
  const std::uint64_t dropped = in.u64();
  const auto read_held = [&](const std::string& what, Cause highest) {
    Held held;
    const std::uint8_t level = in.u8();
    held.run_warning = in.u32();
    held.run_alarm = in.u32();
    held.run_clear = in.u32();
    if (level > static_cast<std::uint8_t>(highest)) {
      refuse(what + " holds level " + std::to_string(level) + "; accepted: 0 to " +
             std::to_string(static_cast<int>(highest)));
    }
    // A reading either has a cause or not; an alarm-level cause is a warning-level one too.
    if ((held.run_warning > 0 && held.run_clear > 0) || held.run_alarm > held.run_warning) {
      refuse(what + " holds runs that no readings give (" + std::to_string(held.run_warning) +
             " with a cause, " + std::to_string(held.run_alarm) + " at alarm level, " +
             std::to_string(held.run_clear) + " without)");
    }
    held.level = static_cast<Cause>(level);
    return held;
  };
  std::vector<PointState> points(points_.size());
  for (std::size_t p = 0; p < points.size(); ++p) {
    const std::string what = "point " + std::to_string(p);
    const std::uint8_t seen = in.u8();
    points[p].last_time_s = in.f64();
    points[p].regime = static_cast<int>(in.u32());
    if (seen > 1 || (seen == 1 && !std::isfinite(points[p].last_time_s))) {
      refuse(what + ": a last reading (" + std::to_string(seen) + ") at " +
             number_text(points[p].last_time_s) + " s");
    }
    points[p].seen = seen == 1;
    points[p].innovation = read_held(what + "'s innovation alarm", Cause::warning);
  }
  std::vector<Held> limits(limits_.size());
  for (std::size_t i = 0; i < limits.size(); ++i) {
    limits[i] = read_held("limit rule " + std::to_string(i), Cause::alarm);
  }
  points_ = std::move(points);
  limits_ = std::move(limits);
  dropped_ = dropped;
}

std::string AlarmBook::describe(const AlarmEvent& event, const AlarmNames& names) const {
  std::string line = event.raised ? "" : "CLEARED ";
  line += level_word(event.level);
  line += " " + name_of(names.points, event.point, "point") + ": ";
  const std::string readings = " for " + std::to_string(settings_.consecutive) +
                               (settings_.consecutive == 1 ? " reading" : " readings");
  switch (event.kind) {
    case AlarmKind::time_to_limit: {
      line += name_of(names.rules, event.rule, "limit rule");
      if (std::isinf(event.value)) {
        line += " not reached within the forecast horizon";
      } else if (event.value <= 0.0) {
        line += " may already be reached (5 % quantile)";
      } else {
        line += " reached in " + duration_text(event.value) + " (5 % quantile)";
      }
      line += event.raised ? ", within the " : ", beyond the ";
      line += duration_text(event.bound) + " lead" + readings;
      break;
    }
    case AlarmKind::innovation: {
      const std::string test = " (chi-square, " + std::to_string(event.dof) + " dof, " +
                               number_text(100.0 * settings_.innovation_probability, 4) + " %)";
      const std::string nis = "NIS " + number_text(event.value, 3);
      if (event.raised) {
        line += "the readings stopped fitting the model: " + nis +
                (event.value < event.bound ? " below " : " above ") + number_text(event.bound, 3) +
                test + readings;
      } else {
        const ChiSquareBand band = innovation_band(event.dof);
        line += "the readings fit the model again: " + nis + " within " +
                number_text(band.lower, 3) + " to " + number_text(band.upper, 3) + test + readings;
      }
      break;
    }
    case AlarmKind::regime_change:
      line += "regime changed from " +
              name_of(names.regimes, static_cast<int>(event.bound), "regime") + " to " +
              name_of(names.regimes, static_cast<int>(event.value), "regime");
      break;
  }
  return line;
}

}  // namespace suffusion::monitor
