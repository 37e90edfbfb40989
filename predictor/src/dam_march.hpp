// The march of DamModel (dam_model.hpp) along a head path, shared by step, forecast and
// time_to_threshold, and what a reading may hold.
#pragma once

#include <cmath>

#include "suffusion/predictor/dam_model.hpp"

namespace suffusion {

namespace dam_detail {
// A head drop beyond 1000 m is no dam's.
inline constexpr double max_head_m = 1000.0;

inline bool valid_reading(const DamReading& r) {
  return std::isfinite(r.time_s) && r.head_m >= 0.0 && r.head_m <= max_head_m;
}
}  // namespace dam_detail

template <class Visit>
DamModel::MarchEnd DamModel::advance(State& s, double t_end, double h_end, long& steps_left, Visit visit) const {
  // Compared as a double first: a span far ahead needs more sub-steps than any integer holds.
  if (!(std::ceil((t_end - s.time_s) / settings_.max_step_s) <= static_cast<double>(steps_left))) {
    return MarchEnd::out_of_steps;
  }
  const double t_start = s.time_s, h_start = s.head_m, span = t_end - t_start;
  CellRates beta;
  for (;;) {
    if (steps_left <= 0) return MarchEnd::out_of_steps;
    const double fastest = decay_rates(s, beta);
    const double longest =
        fastest * settings_.max_step_s > settings_.max_erosion_per_step ? settings_.max_erosion_per_step / fastest
                                                                       : settings_.max_step_s;
    // The fewest equal sub-steps over what is left; at least one: a span far below the longest
    // step divides to 0 (a march would stand still).
    const double left = t_end - s.time_s, quotient = std::ceil(left / longest);
    const bool last = !(quotient > 1.0);
    // The last sub-step ends on the reading exactly, whatever the rounding of the fractions.
    const double t1 = last ? t_end : s.time_s + left / quotient;
    substep(s, t1, last ? h_end : h_start + (h_end - h_start) * ((t1 - t_start) / span), beta);
    --steps_left;
    if (!visit(s)) return MarchEnd::stopped;
    if (last) return MarchEnd::done;
  }
}

template <class Visit>
DamModel::MarchEnd DamModel::march(State& s, double t_end, const DamReading* path, std::size_t length,
                                   std::size_t& next, long& steps_left, Visit visit) const {
  while (s.time_s < t_end) {
    while (next < length && path[next].time_s <= s.time_s) ++next;
    double segment_end = t_end, head_end = s.head_m;  // held after the last point
    if (next < length) {
      const DamReading& point = path[next];
      segment_end = point.time_s <= t_end ? point.time_s : t_end;
      // On the point its head exactly: a forecast through the readings equals stepping them.
      head_end = segment_end == point.time_s
                     ? point.head_m
                     : s.head_m + (point.head_m - s.head_m) * (segment_end - s.time_s) / (point.time_s - s.time_s);
    }
    const MarchEnd end = advance(s, segment_end, head_end, steps_left, visit);
    if (end != MarchEnd::done) return end;
  }
  return MarchEnd::done;
}

}  // namespace suffusion
