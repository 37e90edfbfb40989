#include <algorithm>
#include <cmath>

#include "element_segments.hpp"
#include "suffusion/predictor/element_integrators.hpp"

namespace suffusion {

using detail::finite;
using detail::record;
using detail::segment_ends;
using detail::stop_failed;
using detail::is_output_time;

ElementSeries integrate_rk4(const ElementModel& model, const GradientSchedule& schedule,
                            const OutputTimes& output, double max_step_s) {
  ElementSeries series;
  ElementState y = model.initial_state();
  record(series, model, schedule, 0.0, y);
  double t = 0.0;
  auto f = [&](double time, const ElementState& s) {
    ++series.evaluations;
    return model.derivative(s, schedule.at(time));
  };
  auto axpy = [](const ElementState& s, double a, const ElementState& d) {
    return ElementState{s.mass_loss + a * d.mass_loss, s.void_ratio + a * d.void_ratio};
  };
  double margin_before = model.failure_margin(y);
  for (double end : segment_ends(schedule, output)) {
    const auto steps = static_cast<long>(std::ceil((end - t) / max_step_s - 1e-9));
    const double h = (end - t) / static_cast<double>(std::max(steps, 1L));
    for (long k = 0; k < std::max(steps, 1L); ++k) {
      const ElementState k1 = f(t, y);
      const ElementState k2 = f(t + 0.5 * h, axpy(y, 0.5 * h, k1));
      const ElementState k3 = f(t + 0.5 * h, axpy(y, 0.5 * h, k2));
      const ElementState k4 = f(t + h, axpy(y, h, k3));
      y.mass_loss += h / 6.0 * (k1.mass_loss + 2 * k2.mass_loss + 2 * k3.mass_loss + k4.mass_loss);
      y.void_ratio += h / 6.0 * (k1.void_ratio + 2 * k2.void_ratio + 2 * k3.void_ratio + k4.void_ratio);
      const double t_before = t;
      t = k + 1 == std::max(steps, 1L) ? end : t + h;
      if (!finite(y) || model.failed(y)) {
        // Failure time: where the failure margin, linear over the step, reaches zero.
        const double after = finite(y) ? model.failure_margin(y) : -1.0;
        stop_failed(series, t_before + h * margin_before / (margin_before - after));
        return series;
      }
      margin_before = model.failure_margin(y);
    }
    if (is_output_time(end, output)) record(series, model, schedule, end, y);
  }
  return series;
}

}  // namespace suffusion
