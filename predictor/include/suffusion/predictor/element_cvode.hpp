// SUNDIALS CVODE on the element model: BDF with Newton iterations on a dense linear solver,
// the Jacobian from ElementModel::jacobian (CVODE's own difference Jacobian would clone a
// vector on every evaluation), root finding for failure and the events. Construction
// allocates everything; advance() and restart() allocate nothing
// (tests/predictor/cvode_alloc_test.cpp). integrate_cvode() drives it over a schedule.
#pragma once

#include <memory>
#include <vector>

#include "suffusion/predictor/element_integrators.hpp"

namespace suffusion {

class ElementCvode {
 public:
  enum class Stop { reached, event, failed, error };

  // model and schedule must outlive the integrator.
  ElementCvode(const ElementModel& model, const GradientSchedule& schedule,
               std::vector<EventProbe> probes, double relative_tolerance,
               double absolute_tolerance);
  ~ElementCvode();
  ElementCvode(const ElementCvode&) = delete;
  ElementCvode& operator=(const ElementCvode&) = delete;

  // Integrates toward t_end_s and stops there (never past it), at an event or at failure.
  Stop advance(double t_end_s);
  // After Stop::event: whether probe k fired at time_s().
  bool fired(std::size_t probe) const;
  // Restarts the multistep history at the current time (after a kink of the gradient).
  void restart();

  double time_s() const;
  ElementState state() const;
  int last_flag() const;  // the CVODE return flag of the last call (CV_SUCCESS = 0)
  long evaluations() const;

 private:
  struct Solver;
  std::unique_ptr<Solver> solver_;
};

}  // namespace suffusion
