// One monitored dam of `suffusion monitor`: its ensemble filter (suffusion/predictor/
// dam_filter.hpp), the observations its sensors give of a parsed reading, and after each reading
// the assessment the alarms read: the times to the configured limits (the members' forecasts
// with the head held at its last reading) and the erosion regime.
//
// Regimes, of the ensemble's mean eroded fraction E(t) [-], its rate r over the last week (E
// linear between readings): 0 dormant (r below 1e-4 a day; a dormant dam wakes at 2e-4), 1
// eroding, 2 accelerating (r at least 1e-3 a day and 1.5 times the week's before). Before a week
// of readings: dormant.
#pragma once

#include <array>
#include <memory>
#include <string>
#include <vector>

#include "suffusion/element_files/dam_params_file.hpp"
#include "suffusion/monitor/monitor_config.hpp"
#include "suffusion/monitor/reading_parser.hpp"
#include "suffusion/predictor/dam_filter.hpp"

namespace suffusion::monitor {

inline constexpr std::size_t max_limits = 16;

struct DamAssessment {
  DamFilterOutput output;
  std::array<double, max_limits> earliest_s{}, median_s{};  // per limit: 5 % quantile and median of the time to it
  int regime = 0;
  int observations = 0;
};

class DamPoint {
 public:
  // BadInput naming a sensor's or limit's point that the parameter file lacks, or a filter
  // setting the model refuses.
  DamPoint(const MonitorConfig& config, const DamParamsFile& params);

  // Steps to (time_s, head_m) with the sensors' values of `reading` (sensor k at value_si[k +
  // 1]: field 0 is the head) whose problem is none and that are not `excluded`; returns the
  // model's status (nothing changed unless SUFFUSION_OK).
  suffusion_status take(double time_s, double head_m, const Reading& reading,
                        const std::array<bool, max_sensors>& excluded, DamAssessment& assessment);

  const std::vector<std::string>& point_names() const { return point_names_; }
  const DamFilter& filter() const { return *filter_; }

 private:
  int regime_of(double time_s, double eroded_fraction);
  double eroded_at(double t) const;

  const MonitorConfig& config_;
  std::vector<std::string> point_names_;
  std::vector<int> sensor_point_, limit_point_;
  std::unique_ptr<DamFilter> filter_;
  // The mean eroded fraction's recent history, for the regime: (time, E) of the readings of
  // the last two weeks, oldest first.
  std::array<double, 256> history_t_{}, history_e_{};
  int history_count_ = 0;
  int regime_ = 0;
};

}  // namespace suffusion::monitor
