// `suffusion monitor`'s loop: lines from the input (line_source.hpp) parsed into readings
// (reading_parser.hpp) and screened (reading_screen.hpp), each taken reading stepped through
// the dam's ensemble filter (dam_point.hpp) and assessed by the alarms (alarms.hpp); one JSON
// line per taken reading, per refused line or value and per alarm event on `out`, and a row per
// taken reading in the HDF5 log (run_file.hpp), committed every config.commit_every readings.
//
// Resuming (a log left by a killed or stopped monitor): the log's rows up to its last commit are
// replayed through a fresh filter and alarm book, which are deterministic, so the state is the
// one the killed monitor had; the input's readings at or before the last row's time are then
// skipped as already taken. No reading is applied twice, and none that reached a commit is lost
// (the input holds those after it).
#pragma once

#include <cstddef>
#include <iosfwd>

#include "suffusion/monitor/monitor_config.hpp"

namespace suffusion::monitor {

struct MonitorRunOptions {
  bool resume = false;     // go on from the log's last commit
  bool overwrite = false;  // replace an existing log
};

struct MonitorSummary {
  std::size_t lines = 0;            // read from the input
  std::size_t taken = 0;            // readings stepped and logged in this run
  std::size_t replayed = 0;         // rows of the log replayed on resuming
  std::size_t already_taken = 0;    // input readings at or before the log's last row, skipped
  std::size_t refused_lines = 0;    // whole lines or readings refused (with their reasons on `out`)
  std::size_t refused_values = 0;   // single sensor values refused or left out (stuck)
  std::size_t alarm_events = 0;     // raised, escalated or cleared
};

// Throws BadInput for a monitor that cannot start (its parameter file, a point it names, an
// existing log without resume or overwrite); reading problems are reported on `out`, never
// thrown.
MonitorSummary run_monitor(const MonitorConfig& config, const MonitorRunOptions& options, std::ostream& out);

}  // namespace suffusion::monitor
