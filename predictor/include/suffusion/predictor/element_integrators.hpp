// Integration of the element model over a hydraulic-gradient schedule, with output rows at a
// fixed interval. Four methods, compared in docs/integrators.md:
//   - fixed-step classical Runge-Kutta (RK4), steps aligned with every output time and every
//     schedule breakpoint (the schedule is smooth in between);
//   - fixed-step exponential midpoint, the same alignment, with the erosion advanced by its
//     exact exponential solution (no step limit from the erosion rate);
//   - fixed-step Rosenbrock ROS2 (linearly implicit, L-stable), the same alignment;
//   - SUNDIALS CVODE (BDF, Newton with a dense linear solver), restarted at every breakpoint,
//     as the accuracy reference.
// All stop at the first failure of the sample (eta reaches M_p) or solver error and say so,
// and report the events of the request (onset, thresholds of mass loss and axial strain).
// These drivers allocate their result; the embedded stepping path is the C ABI.
#pragma once

#include <limits>
#include <string>
#include <vector>

#include "suffusion/predictor/element_model.hpp"
#include "suffusion/predictor/gradient_schedule.hpp"

namespace suffusion {

// An event: a quantity reached its threshold, located within a step (CVODE's root finding;
// linear interpolation over an RK4 step).
struct ElementEvent {
  const char* name;  // "onset", "mass_loss_threshold", "axial_strain_threshold"
  double time_s;
};

struct ElementSeries {
  std::vector<ElementEvent> events;  // in time order, each at most once
  std::vector<double> time_s;
  std::vector<double> gradient;
  std::vector<ElementResponse> rows;
  bool completed = true;       // false: stopped early, see stop_reason
  double stop_time_s = 0.0;
  std::string stop_reason;     // "sample failed: eta reached M_p", "CVODE error -3", ...
  long evaluations = 0;        // right-hand-side evaluations
};

struct OutputRequest {
  double end_s = 0.0;
  double interval_s = 0.0;
  double onset_mass_loss = 0.01;  // "onset": this fraction of the fines eroded
  double alarm_mass_loss = std::numeric_limits<double>::quiet_NaN();     // NaN: no such event
  double alarm_axial_strain = std::numeric_limits<double>::quiet_NaN();  // NaN: no such event
};

// An event the integrators watch for: its name, and how far the state is past its threshold
// (event_value crosses zero upward when the event happens).
struct EventProbe {
  const char* name;
  double threshold;
  bool axial;  // axial strain; else mass loss
};

std::vector<EventProbe> event_probes(const OutputRequest& output);
double event_value(const EventProbe& probe, const ElementModel& model, const ElementState& y);

ElementSeries integrate_rk4(const ElementModel& model, const GradientSchedule& schedule,
                            const OutputRequest& output, double max_step_s);

// Exponential midpoint (exponential_step.hpp): exact erosion update, no stability limit.
ElementSeries integrate_exponential(const ElementModel& model, const GradientSchedule& schedule,
                                    const OutputRequest& output, double max_step_s);

// Rosenbrock ROS2 (rosenbrock_step.hpp): L-stable, second order, no stability limit.
ElementSeries integrate_rosenbrock(const ElementModel& model, const GradientSchedule& schedule,
                                   const OutputRequest& output, double max_step_s);

ElementSeries integrate_cvode(const ElementModel& model, const GradientSchedule& schedule,
                              const OutputRequest& output, double relative_tolerance,
                              double absolute_tolerance);

}  // namespace suffusion
