#include <algorithm>
#include <cmath>

#include "element_segments.hpp"
#include "suffusion/predictor/element_integrators.hpp"
#include "suffusion/predictor/exponential_step.hpp"
#include "suffusion/predictor/rk4_step.hpp"
#include "suffusion/predictor/rosenbrock_step.hpp"

namespace suffusion {

using detail::finite;
using detail::record;
using detail::segment_ends;
using detail::stop_failed;
using detail::is_output_time;

namespace {

// Steps of at most max_step, landing exactly on `end` when little would be left: the methods
// that need no stability cut.
struct PlainStepSize {
  template <class GradientAt>
  double operator()(const ElementState&, double t, double end, double max_step, const GradientAt&) const {
    return t + 1.01 * max_step >= end ? end - t : max_step;
  }
};
constexpr PlainStepSize plain_step_size{};

// The fixed-step loop shared by RK4, the exponential midpoint and the Rosenbrock method: steps of at most
// max_step (and of what step_size allows), aligned with outputs and breakpoints; failure
// located by bisection within its step, events by linear interpolation.
template <class Step, class StepSize>
ElementSeries integrate_fixed(const ElementModel& model, const GradientSchedule& schedule,
                              const OutputRequest& output, double max_step_s, Step step,
                              StepSize step_size) {
  ElementSeries series;
  ElementState y = model.initial_state();
  record(series, model, schedule, 0.0, y);
  double t = 0.0;
  const auto gradient_at = [&](double time) {
    ++series.evaluations;
    return schedule.at(time);
  };
  const std::vector<EventProbe> probes = event_probes(output);
  std::vector<double> before(probes.size());
  std::vector<bool> found(probes.size(), false);
  for (std::size_t e = 0; e < probes.size(); ++e) before[e] = event_value(probes[e], model, y);
  for (double end : segment_ends(schedule, output)) {
    while (t < end) {
      const double h = step_size(y, t, end, max_step_s, gradient_at);
      const ElementState y_before = y;
      y = step(model, y, t, h, gradient_at);
      const double t_before = t;
      t = t + h >= end ? end : t + h;
      if (!finite(y) || model.failed(y)) {
        // Failure time: bisect the step (taken again from its start) for where the failure
        // margin reaches zero.
        double lo = 0.0;
        double hi = h;
        for (int k = 0; k < 40 && hi - lo > 1e-6 * h; ++k) {
          const double mid = 0.5 * (lo + hi);
          const ElementState probe = step(model, y_before, t_before, mid, gradient_at);
          (finite(probe) && !model.failed(probe) ? lo : hi) = mid;
        }
        stop_failed(series, t_before + 0.5 * (lo + hi));
        return series;
      }
      for (std::size_t e = 0; e < probes.size(); ++e) {
        const double after = event_value(probes[e], model, y);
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

}  // namespace

ElementSeries integrate_rk4(const ElementModel& model, const GradientSchedule& schedule,
                            const OutputRequest& output, double max_step_s) {
  return integrate_fixed(
      model, schedule, output, max_step_s,
      [](const ElementModel& m, const ElementState& y, double t, double h, const auto& g) {
        return rk4_step(m, y, t, h, g);
      },
      [&model](const ElementState& y, double t, double end, double max_step, const auto& g) {
        return rk4_step_size(model, y, t, end, max_step, g);
      });
}

ElementSeries integrate_exponential(const ElementModel& model, const GradientSchedule& schedule,
                                    const OutputRequest& output, double max_step_s) {
  return integrate_fixed(
      model, schedule, output, max_step_s,
      [](const ElementModel& m, const ElementState& y, double t, double h, const auto& g) {
        return exponential_step(m, y, t, h, g);
      },
      plain_step_size);
}

ElementSeries integrate_rosenbrock(const ElementModel& model, const GradientSchedule& schedule,
                                   const OutputRequest& output, double max_step_s) {
  return integrate_fixed(
      model, schedule, output, max_step_s,
      [](const ElementModel& m, const ElementState& y, double t, double h, const auto& g) {
        return rosenbrock_step(m, y, t, h, g);
      },
      plain_step_size);
}

}  // namespace suffusion
