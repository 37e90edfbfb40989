// Integration of the element model over a hydraulic-gradient schedule, with output rows at a
// fixed interval. Two methods, compared in docs/integrators.md:
//   - fixed-step classical Runge-Kutta (RK4), steps aligned with every output time and every
//     schedule breakpoint (the schedule is smooth in between);
//   - SUNDIALS CVODE (BDF, Newton with a dense linear solver), restarted at every breakpoint,
//     as the accuracy reference.
// Both stop at the first failure of the sample (eta reaches M_p) or solver error and say so.
// These drivers allocate their result; the embedded stepping path is the C ABI.
#pragma once

#include <string>
#include <vector>

#include "suffusion/predictor/element_model.hpp"
#include "suffusion/predictor/gradient_schedule.hpp"

namespace suffusion {

struct ElementSeries {
  std::vector<double> time_s;
  std::vector<double> gradient;
  std::vector<ElementResponse> rows;
  bool completed = true;       // false: stopped early, see stop_reason
  double stop_time_s = 0.0;
  std::string stop_reason;     // "sample failed: eta reached M_p", "CVODE error -3", ...
  long evaluations = 0;        // right-hand-side evaluations
};

struct OutputTimes {
  double end_s = 0.0;
  double interval_s = 0.0;
};

ElementSeries integrate_rk4(const ElementModel& model, const GradientSchedule& schedule,
                            const OutputTimes& output, double max_step_s);

ElementSeries integrate_cvode(const ElementModel& model, const GradientSchedule& schedule,
                              const OutputTimes& output, double relative_tolerance,
                              double absolute_tolerance);

}  // namespace suffusion
