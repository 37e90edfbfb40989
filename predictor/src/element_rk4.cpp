#include <algorithm>
#include <cmath>

#include "element_segments.hpp"
#include "suffusion/predictor/element_integrators.hpp"
#include "suffusion/predictor/rk4_step.hpp"

namespace suffusion {

using detail::finite;
using detail::record;
using detail::segment_ends;
using detail::stop_failed;
using detail::is_output_time;

ElementSeries integrate_rk4(const ElementModel& model, const GradientSchedule& schedule,
                            const OutputRequest& output, double max_step_s) {
  ElementSeries series;
  ElementState y = model.initial_state();
  record(series, model, schedule, 0.0, y);
  double t = 0.0;
  const auto gradient_at = [&](double time) {
    ++series.evaluations;
    return schedule.at(time);
  };
  double margin_before = model.failure_margin(y);
  const std::vector<detail::EventProbe> probes = detail::event_probes(output);
  std::vector<double> before(probes.size());
  std::vector<bool> found(probes.size(), false);
  for (std::size_t e = 0; e < probes.size(); ++e) before[e] = detail::event_value(probes[e], model, y);
  for (double end : segment_ends(schedule, output)) {
    while (t < end) {
      const double h = rk4_step_size(model, y, t, end, max_step_s, gradient_at);
      y = rk4_step(model, y, t, h, gradient_at);
      const double t_before = t;
      t = t + h >= end ? end : t + h;
      if (!finite(y) || model.failed(y)) {
        // Failure time: where the failure margin, linear over the step, reaches zero.
        const double after = finite(y) ? model.failure_margin(y) : -1.0;
        stop_failed(series, t_before + h * margin_before / (margin_before - after));
        return series;
      }
      margin_before = model.failure_margin(y);
      for (std::size_t e = 0; e < probes.size(); ++e) {
        const double after = detail::event_value(probes[e], model, y);
        if (!found[e] && before[e] < 0.0 && after >= 0.0) {
          found[e] = true;
          series.events.push_back({probes[e].name, t_before + h * before[e] / (before[e] - after)});
        }
        before[e] = after;
      }
    }
    if (is_output_time(end, output)) record(series, model, schedule, end, y);
  }
  return series;
}

}  // namespace suffusion
