#include "suffusion/predictor/element_cvode.hpp"

#include <cvode/cvode.h>
#include <nvector/nvector_serial.h>
#include <sundials/sundials_context.h>
#include <sunlinsol/sunlinsol_dense.h>
#include <sunmatrix/sunmatrix_dense.h>

#include <cmath>
#include <cstdlib>
#include <string>

#include "element_segments.hpp"

namespace suffusion {

namespace {

ElementState state_of(N_Vector y) {
  const sunrealtype* v = N_VGetArrayPointer(y);
  return {v[0], v[1]};
}

// suffusion reports solver failures itself, with the state and time.
void silent(int, const char*, const char*, char*, void*) {}

}  // namespace

// The SUNDIALS objects, released in reverse order of creation, and what the callbacks see.
struct ElementCvode::Solver {
  const ElementModel* model;
  const GradientSchedule* schedule;
  std::vector<EventProbe> probes;
  std::vector<int> found;
  long evaluations = 0;
  int flag = CV_SUCCESS;
  double t = 0.0;

  SUNContext context = nullptr;
  N_Vector y = nullptr;
  SUNMatrix jacobian = nullptr;
  SUNLinearSolver linear_solver = nullptr;
  void* cvode = nullptr;

  ~Solver() {
    CVodeFree(&cvode);
    SUNLinSolFree(linear_solver);
    SUNMatDestroy(jacobian);
    N_VDestroy(y);
    SUNContext_Free(&context);
  }

  static int rhs(sunrealtype t, N_Vector y, N_Vector dydt, void* user) {
    auto* s = static_cast<Solver*>(user);
    ++s->evaluations;
    const ElementState d = s->model->derivative(state_of(y), s->schedule->at(t));
    sunrealtype* out = N_VGetArrayPointer(dydt);
    out[0] = d.mass_loss;
    out[1] = d.void_ratio;
    return std::isfinite(d.mass_loss) && std::isfinite(d.void_ratio) ? 0 : 1;
  }

  static int jac(sunrealtype t, N_Vector y, N_Vector, SUNMatrix J, void* user, N_Vector, N_Vector,
                 N_Vector) {
    auto* s = static_cast<Solver*>(user);
    s->evaluations += 4;
    const ElementJacobian j = s->model->jacobian(state_of(y), s->schedule->at(t));
    SM_ELEMENT_D(J, 0, 0) = j.mass_loss_by_mass_loss;
    SM_ELEMENT_D(J, 0, 1) = j.mass_loss_by_void_ratio;
    SM_ELEMENT_D(J, 1, 0) = j.void_ratio_by_mass_loss;
    SM_ELEMENT_D(J, 1, 1) = j.void_ratio_by_void_ratio;
    const bool finite = std::isfinite(j.mass_loss_by_mass_loss) && std::isfinite(j.mass_loss_by_void_ratio) &&
                        std::isfinite(j.void_ratio_by_mass_loss) && std::isfinite(j.void_ratio_by_void_ratio);
    return finite ? 0 : 1;
  }

  // g[0] = failure margin (falls through zero at failure); g[1...] = the events' values (rise
  // through zero when they happen).
  static int roots(sunrealtype, N_Vector y, sunrealtype* g, void* user) {
    const auto* s = static_cast<Solver*>(user);
    const ElementState state = state_of(y);
    g[0] = s->model->failure_margin(state);
    for (std::size_t e = 0; e < s->probes.size(); ++e) g[e + 1] = event_value(s->probes[e], *s->model, state);
    return 0;
  }
};

ElementCvode::ElementCvode(const ElementModel& model, const GradientSchedule& schedule,
                           std::vector<EventProbe> probes, double relative_tolerance,
                           double absolute_tolerance)
    : solver_(std::make_unique<Solver>()) {
  Solver& s = *solver_;
  s.model = &model;
  s.schedule = &schedule;
  s.probes = std::move(probes);
  const int roots = static_cast<int>(s.probes.size()) + 1;
  s.found.assign(static_cast<std::size_t>(roots), 0);
  std::vector<int> directions(static_cast<std::size_t>(roots), 1);
  directions[0] = -1;

  const ElementState y0 = model.initial_state();
  SUNContext_Create(nullptr, &s.context);
  s.y = N_VNew_Serial(2, s.context);
  N_VGetArrayPointer(s.y)[0] = y0.mass_loss;
  N_VGetArrayPointer(s.y)[1] = y0.void_ratio;
  s.cvode = CVodeCreate(CV_BDF, s.context);
  s.jacobian = SUNDenseMatrix(2, 2, s.context);
  s.linear_solver = SUNLinSol_Dense(s.y, s.jacobian, s.context);
  int& flag = s.flag;
  flag = CVodeInit(s.cvode, Solver::rhs, 0.0, s.y);
  if (flag == CV_SUCCESS) flag = CVodeSStolerances(s.cvode, relative_tolerance, absolute_tolerance);
  if (flag == CV_SUCCESS) flag = CVodeSetUserData(s.cvode, &s);
  if (flag == CV_SUCCESS) flag = CVodeSetLinearSolver(s.cvode, s.linear_solver, s.jacobian);
  if (flag == CV_SUCCESS) flag = CVodeSetJacFn(s.cvode, Solver::jac);
  if (flag == CV_SUCCESS) flag = CVodeSetMaxNumSteps(s.cvode, 100000);
  if (flag == CV_SUCCESS) flag = CVodeRootInit(s.cvode, roots, Solver::roots);
  if (flag == CV_SUCCESS) flag = CVodeSetRootDirection(s.cvode, directions.data());
  if (flag == CV_SUCCESS) flag = CVodeSetErrHandlerFn(s.cvode, silent, nullptr);
}

ElementCvode::~ElementCvode() = default;

ElementCvode::Stop ElementCvode::advance(double t_end_s) {
  Solver& s = *solver_;
  if (s.flag == CV_SUCCESS || s.flag == CV_ROOT_RETURN) s.flag = CVodeSetStopTime(s.cvode, t_end_s);
  if (s.flag == CV_SUCCESS) s.flag = CVode(s.cvode, t_end_s, s.y, &s.t, CV_NORMAL);
  if (s.flag == CV_TSTOP_RETURN) s.flag = CV_SUCCESS;
  if (s.flag == CV_ROOT_RETURN) {
    CVodeGetRootInfo(s.cvode, s.found.data());
    return s.found[0] != 0 ? Stop::failed : Stop::event;
  }
  return s.flag == CV_SUCCESS ? Stop::reached : Stop::error;
}

bool ElementCvode::fired(std::size_t probe) const { return solver_->found[probe + 1] != 0; }

void ElementCvode::restart() {
  Solver& s = *solver_;
  if (s.flag == CV_SUCCESS) s.flag = CVodeReInit(s.cvode, s.t, s.y);
}

double ElementCvode::time_s() const { return solver_->t; }
ElementState ElementCvode::state() const { return state_of(solver_->y); }
int ElementCvode::last_flag() const { return solver_->flag; }
long ElementCvode::evaluations() const { return solver_->evaluations; }

ElementSeries integrate_cvode(const ElementModel& model, const GradientSchedule& schedule,
                              const OutputRequest& output, double relative_tolerance,
                              double absolute_tolerance) {
  ElementSeries series;
  detail::record(series, model, schedule, 0.0, model.initial_state());
  const std::vector<EventProbe> probes = event_probes(output);
  ElementCvode cvode(model, schedule, probes, relative_tolerance, absolute_tolerance);
  ElementCvode::Stop stop = ElementCvode::Stop::reached;
  for (double end : detail::segment_ends(schedule, output)) {
    stop = cvode.advance(end);
    while (stop == ElementCvode::Stop::event) {
      for (std::size_t e = 0; e < probes.size(); ++e) {
        if (cvode.fired(e)) series.events.push_back({probes[e].name, cvode.time_s()});
      }
      stop = cvode.advance(end);
    }
    if (stop != ElementCvode::Stop::reached) break;
    if (detail::is_output_time(end, output)) detail::record(series, model, schedule, end, cvode.state());
    // The schedule has a kink at every breakpoint: restart the multistep history there.
    cvode.restart();
  }
  series.evaluations = cvode.evaluations();
  if (stop == ElementCvode::Stop::failed) detail::stop_failed(series, cvode.time_s());
  if (stop == ElementCvode::Stop::error) {
    series.completed = false;
    series.stop_time_s = cvode.time_s();
    char* name = CVodeGetReturnFlagName(cvode.last_flag());  // allocated by SUNDIALS
    series.stop_reason = std::string("CVODE error ") + name;
    free(name);
  }
  return series;
}

}  // namespace suffusion
