// The `monitor` file of `suffusion monitor`: one monitored dam (its dam_params file), where its
// readings come from and which column is which sensor (quantity, watched point, unit, noise),
// the filter, the alarms and the log. Keys, units and ranges are declared once in
// monitor_config.cpp; `suffusion keys monitor` prints them. The struct holds them in SI.
#pragma once

#include <string>
#include <vector>

#include "suffusion/common/config.hpp"
#include "suffusion/monitor/reading_parser.hpp"
#include "suffusion/predictor/dam_filter.hpp"

namespace suffusion::monitor {

struct SensorConfig {
  std::string field;      // column or JSON key
  DamObserved quantity;
  std::string point;      // the dam_params file's point name (ignored for the discharge)
  std::string unit;       // of the readings
  double to_si;           // SI = reading * to_si
  double noise_si;        // the error's standard deviation, SI
  double min_si, max_si;  // its physical range, SI
};

struct LimitConfig {
  DamModel::Quantity quantity;  // settlement (rises to) or fines_content (falls to) at a point
  std::string point;
  double limit_si;
  double warning_lead_s, alarm_lead_s;
  std::string name;  // "crest settlement 20 mm"
};

struct MonitorConfig {
  std::string name, description;
  std::string params_file;  // resolved beside the monitor file
  std::string input_file;   // "-": standard input; else resolved beside the monitor file
  InputFormat format = InputFormat::csv;
  bool follow = false;
  double idle_stop_s = 0.0;  // following: stop after this long without a line (0: never)
  std::string time_field;
  double time_to_s = 1.0;
  std::string head_field;
  double head_to_m = 1.0;
  std::vector<SensorConfig> sensors;
  DamFilterSettings filter;
  std::vector<LimitConfig> limits;
  double horizon_s = 0.0;  // of the forecasts behind the times to a limit
  int consecutive = 3;
  double innovation_probability = 0.99;
  double gap_s = 0.0;  // a longer time between readings is reported (0: never)
  int stuck_count = 5;
  std::string log_file;  // the HDF5 log (default runs/monitor/<name>.h5)
  int commit_every = 1;  // readings between the log's commits
  std::string config_toml;
};

namespace config {
const suffusion::config::SceneSchema& monitor_schema();
}

// The typed monitor from a table validated against monitor_schema().
MonitorConfig make_monitor_config(const suffusion::config::SceneTable& table);

// The readings' layout: field 0 the head (0 to 1000 m), then the sensors in their order.
ReadingLayout reading_layout(const MonitorConfig& config);

}  // namespace suffusion::monitor
