// The alarms of `suffusion monitor`: after each reading of a monitored point (a dam, a soil
// element, a tunnel ring) the ensemble Kalman filter gives the point's assessment, and the
// AlarmBook decides from it which alarms to raise and which to clear (docs/monitor-alarms.md).
//
//  - time to a limit, per LimitRule: a warning when the earliest plausible time to the limit (the
//    5 % quantile of the ensemble's forecast) is within the rule's warning lead, an alarm when it
//    is within its alarm lead;
//  - innovation: a warning when the reading's normalised innovation squared (NIS) is outside the
//    central chi-square band (chi_square.hpp): the readings no longer fit the model;
//  - regime change: an event when the point's erosion regime code changes.
//
// A held alarm (time to a limit, innovation) is raised after `consecutive` readings in a row with
// its cause, so that one stray reading raises nothing, and cleared after as many in a row without
// it. It is raised once, escalated once (warning to alarm) and cleared once: never repeated while
// its state stays. An alarm does not step back to a warning: it holds until it clears.
//
// Pure logic: no I/O, deterministic, and assess() never allocates.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "suffusion/monitor/chi_square.hpp"

namespace suffusion::monitor {

enum class AlarmLevel : std::uint8_t { info, warning, alarm };
enum class AlarmKind : std::uint8_t { time_to_limit, regime_change, innovation };

// A threshold on a predicted quantity of one point; its name ("crest settlement 20 mm") is the
// caller's, passed to describe() in AlarmNames::rules.
struct LimitRule {
  int point;              // the monitored point, 0 to point_count - 1
  int quantity;           // the caller's index of the predicted quantity, >= 0
  double warning_lead_s;  // [s] warning when the limit may be reached within this; finite
  double alarm_lead_s;    // [s] alarm when within this; 0 <= alarm_lead_s <= warning_lead_s
};

struct AlarmSettings {
  std::vector<LimitRule> limits;
  // The probability inside the chi-square band a reading's NIS must fall in, 0 < p < 1.
  double innovation_probability = 0.99;
  // The readings in a row, >= 1, that must show a cause before its alarm is raised (and not show
  // it before it is cleared): the "three consecutive readings" rule, for limits and innovation.
  int consecutive = 3;
  bool regime_alarms = true;  // events on regime changes
};

// One point after one reading.
struct PointAssessment {
  double time_s;  // [s] the reading's time, after the point's previous reading
  // [s] per LimitRule index (the size of AlarmSettings::limits; only this point's rules are
  // read): the 5 % quantile of the time from now to the limit, INFINITY beyond the forecast
  // horizon, <= 0 when it may already be reached.
  std::span<const double> earliest_time_to_limit_s;
  int regime;  // the erosion regime code, higher is worse (e.g. 0 none, 1 stable, 2 accelerating)
  double nis;  // the reading's normalised innovation squared, >= 0
  int dof;     // the observations behind the NIS; 0: none this reading, no innovation test
};

struct AlarmEvent {
  double time_s;  // [s] the reading's
  int point;
  AlarmKind kind;
  AlarmLevel level;  // raised: the level now; cleared: the level the alarm had
  bool raised;       // true: raised, or escalated to a higher level; false: cleared
  int rule;          // the LimitRule index for time_to_limit; -1 otherwise
  // The value behind it: the earliest time to the limit [s], the NIS, or the new regime.
  double value;
  // What it was compared with: the lead [s] (the warning lead when cleared), the chi-square
  // band's violated end (its upper end when cleared), or the old regime.
  double bound;
  int dof;  // innovation: the reading's degrees of freedom; 0 otherwise
};

// The names describe() gives the indices of an event; an index without a name reads "point 3",
// "limit rule 2", "regime 4".
struct AlarmNames {
  std::span<const std::string> points;   // per point
  std::span<const std::string> rules;    // per LimitRule index, e.g. "crest settlement 20 mm"
  std::span<const std::string> regimes;  // per regime code, e.g. "none", "stable", "accelerating"
};

class AlarmBook {
 public:
  // Throws std::invalid_argument naming the setting, its value and what is accepted.
  AlarmBook(AlarmSettings settings, int point_count);

  // Evaluates `point` after a reading and writes the events it causes to the front of `events`,
  // returning their count: time-to-limit rules in index order, then innovation, then regime (the
  // first kept when `events` is short; the excess only counted, in dropped(), the state changing
  // all the same). Throws std::invalid_argument for a bad assessment, changing nothing.
  std::size_t assess(int point, const PointAssessment& assessment, std::span<AlarmEvent> events);
  // The most events one assess() of `point` can give: its rules, innovation and regime.
  std::size_t max_events(int point) const;

  // The held alarms: kind time_to_limit with a rule of `point`, or innovation with rule -1.
  // Regime changes are events, never held: not active. Throws std::invalid_argument otherwise.
  bool active(int point, AlarmKind kind, int rule = -1) const;
  std::optional<AlarmLevel> level(int point, AlarmKind kind, int rule = -1) const;  // if active

  std::size_t dropped() const { return dropped_; }

  // The book's state as plain bytes, for a monitor's checkpoint: a restored book neither repeats
  // the alarms raised before nor forgets the readings counted towards one. restore() refuses
  // (std::invalid_argument, the book unchanged) a state of other points or rules, or corrupt.
  std::vector<std::uint8_t> save() const;
  void restore(std::span<const std::uint8_t> state);

  // The central chi-square band at the settings' probability: for dof up to
  // chi_square_exact_max_dof from a table made at construction, above by chi_square_band() (its
  // approximation, allocation-free too). Throws std::invalid_argument for dof < 1.
  ChiSquareBand innovation_band(int dof) const;

  // One line for a person, e.g. "ALARM dam: crest settlement 20 mm reached in 12.3 d (5 %
  // quantile), within the 14 d lead for 3 readings".
  std::string describe(const AlarmEvent& event, const AlarmNames& names) const;

 private:
  enum class Cause : std::uint8_t { none, warning, alarm };  // a reading's, or a held level
  // A held alarm: its level (none while not raised) and the runs of readings behind it.
  struct Held {
    Cause level = Cause::none;
    std::uint32_t run_warning = 0;  // readings in a row with a cause at warning level or worse
    std::uint32_t run_alarm = 0;    // readings in a row with a cause at alarm level
    std::uint32_t run_clear = 0;    // readings in a row without a cause
  };
  struct PointState {
    bool seen = false;  // a reading was assessed
    double last_time_s = 0.0;
    int regime = 0;
    Held innovation;
  };
  enum class Change : std::uint8_t { none, raised, cleared };
  struct Step {
    Change change;
    Cause level;  // raised: the new level; cleared: the old one
  };
  static AlarmLevel level_of(Cause held);  // of a raised alarm
  static Step step(Held& held, Cause cause, std::uint32_t consecutive);
  void check(int point, const PointAssessment& assessment) const;
  std::span<const int> rules_of(int point) const;

  AlarmSettings settings_;
  std::vector<PointState> points_;
  std::vector<Held> limits_;             // per LimitRule index
  std::vector<int> rules_by_point_;      // rule indices, grouped by point
  std::vector<std::size_t> first_rule_;  // point p's: rules_by_point_[first_rule_[p], [p + 1])
  std::array<ChiSquareBand, chi_square_exact_max_dof> bands_;  // dof 1 at index 0
  std::size_t dropped_ = 0;
};

}  // namespace suffusion::monitor
