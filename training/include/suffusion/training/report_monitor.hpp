// `suffusion report monitor`: a twin experiment of the monitor, whose truth is known (a fem_ref
// run the readings were made from, scripts/make-monitor-twin.py): the monitor file's readings
// stepped through its dam filter with the observations and without (the fitted set alone, the
// prior's members); at every 30th day the ensembles' forecasts of the settlement of the crest
// and the slope toe under the truth's head path, their error against the truth at leads of 0
// to 120 days and how often the truth falls inside their 5-95 % intervals.
#pragma once

#include <iosfwd>
#include <string>

namespace suffusion::training {

struct MonitorReportOptions {
  std::string monitor_file;  // kind = "monitor"
  std::string truth_file;    // CSV: time_d, head_m, settlement_crest_m, settlement_slope_toe_m
  std::string out_dir;
};

// Writes OUT_DIR/{monitor-lead-time.csv, monitor-lead-time.png, monitor-crest.png} and prints
// the figures; returns 0.
int report_monitor(const MonitorReportOptions& options, std::ostream& out);

}  // namespace suffusion::training
