// Helpers shared by the element integrators: where segments end (outputs and breakpoints),
// which times are output rows, and recording a row. Private to the predictor.
#pragma once

#include <algorithm>
#include <cmath>
#include <vector>

#include "suffusion/predictor/element_integrators.hpp"

namespace suffusion::detail {

// Segment ends: every output time and every breakpoint inside (0, end], sorted, unique.
inline std::vector<double> segment_ends(const GradientSchedule& schedule, const OutputRequest& out) {
  std::vector<double> ends;
  const auto rows = static_cast<long>(std::floor(out.end_s / out.interval_s + 1e-9));
  for (long k = 1; k <= rows; ++k) ends.push_back(static_cast<double>(k) * out.interval_s);
  if (ends.empty() || ends.back() < out.end_s) ends.push_back(out.end_s);
  for (const GradientBreakpoint& b : schedule.breakpoints()) {
    if (b.time_s > 0.0 && b.time_s < out.end_s) ends.push_back(b.time_s);
  }
  std::sort(ends.begin(), ends.end());
  ends.erase(std::unique(ends.begin(), ends.end()), ends.end());
  return ends;
}

inline bool is_output_time(double t, const OutputRequest& out) {
  const double k = std::round(t / out.interval_s);
  return std::fabs(t - k * out.interval_s) <= 1e-9 * out.interval_s || t == out.end_s;
}

inline void record(ElementSeries& series, const ElementModel& model, const GradientSchedule& schedule,
            double t, const ElementState& y) {
  const double i = schedule.at(t);
  series.time_s.push_back(t);
  series.gradient.push_back(i);
  series.rows.push_back(model.response(y, i));
}

inline bool finite(const ElementState& y) { return std::isfinite(y.mass_loss) && std::isfinite(y.void_ratio); }

inline void stop_failed(ElementSeries& series, double t) {
  series.completed = false;
  series.stop_time_s = t;
  series.stop_reason = "sample failed: the stress ratio reached the peak ratio M_p or the shear "
                       "strain reached the failure strain";
}


}  // namespace suffusion::detail
