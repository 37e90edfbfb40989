#include <cvode/cvode.h>
#include <nvector/nvector_serial.h>
#include <sundials/sundials_context.h>
#include <sunlinsol/sunlinsol_dense.h>
#include <sunmatrix/sunmatrix_dense.h>

#include <cmath>
#include <cstdlib>
#include <vector>

#include "element_segments.hpp"
#include "suffusion/predictor/element_integrators.hpp"

namespace suffusion {

using detail::is_output_time;
using detail::record;
using detail::segment_ends;
using detail::stop_failed;

namespace {

struct CvodeData {
  const ElementModel* model;
  const GradientSchedule* schedule;
  long* evaluations;
  const std::vector<detail::EventProbe>* probes;
};

int element_rhs(sunrealtype t, N_Vector y, N_Vector dydt, void* user) {
  auto* data = static_cast<CvodeData*>(user);
  ++*data->evaluations;
  const sunrealtype* v = N_VGetArrayPointer(y);
  const ElementState state{v[0], v[1]};
  const ElementState d = data->model->derivative(state, data->schedule->at(t));
  sunrealtype* out = N_VGetArrayPointer(dydt);
  out[0] = d.mass_loss;
  out[1] = d.void_ratio;
  return std::isfinite(d.mass_loss) && std::isfinite(d.void_ratio) ? 0 : 1;
}

// g[0] = failure margin (falls through zero at failure); g[1...] = the events' values (rise
// through zero when they happen).
int event_roots(sunrealtype, N_Vector y, sunrealtype* g, void* user) {
  const auto* data = static_cast<CvodeData*>(user);
  const sunrealtype* v = N_VGetArrayPointer(y);
  const ElementState state{v[0], v[1]};
  g[0] = data->model->failure_margin(state);
  for (std::size_t e = 0; e < data->probes->size(); ++e) {
    g[e + 1] = detail::event_value((*data->probes)[e], *data->model, state);
  }
  return 0;
}

// suffusion reports solver failures itself, with the state and time.
void silent(int, const char*, const char*, char*, void*) {}

// Owners of the SUNDIALS objects, released in reverse order of creation.
struct Sundials {
  SUNContext context = nullptr;
  N_Vector y = nullptr;
  SUNMatrix jacobian = nullptr;
  SUNLinearSolver solver = nullptr;
  void* cvode = nullptr;
  ~Sundials() {
    CVodeFree(&cvode);
    SUNLinSolFree(solver);
    SUNMatDestroy(jacobian);
    N_VDestroy(y);
    SUNContext_Free(&context);
  }
};

}  // namespace

ElementSeries integrate_cvode(const ElementModel& model, const GradientSchedule& schedule,
                              const OutputRequest& output, double relative_tolerance,
                              double absolute_tolerance) {
  ElementSeries series;
  ElementState y0 = model.initial_state();
  record(series, model, schedule, 0.0, y0);
  const std::vector<detail::EventProbe> probes = detail::event_probes(output);
  CvodeData data{&model, &schedule, &series.evaluations, &probes};
  const int roots = static_cast<int>(probes.size()) + 1;
  std::vector<int> directions(static_cast<std::size_t>(roots), 1);
  directions[0] = -1;
  std::vector<int> found(static_cast<std::size_t>(roots), 0);

  Sundials s;
  SUNContext_Create(nullptr, &s.context);
  s.y = N_VNew_Serial(2, s.context);
  N_VGetArrayPointer(s.y)[0] = y0.mass_loss;
  N_VGetArrayPointer(s.y)[1] = y0.void_ratio;
  s.cvode = CVodeCreate(CV_BDF, s.context);
  s.jacobian = SUNDenseMatrix(2, 2, s.context);
  s.solver = SUNLinSol_Dense(s.y, s.jacobian, s.context);
  int status = CVodeInit(s.cvode, element_rhs, 0.0, s.y);
  if (status == CV_SUCCESS) status = CVodeSStolerances(s.cvode, relative_tolerance, absolute_tolerance);
  if (status == CV_SUCCESS) status = CVodeSetUserData(s.cvode, &data);
  if (status == CV_SUCCESS) status = CVodeSetLinearSolver(s.cvode, s.solver, s.jacobian);
  if (status == CV_SUCCESS) status = CVodeSetMaxNumSteps(s.cvode, 100000);
  if (status == CV_SUCCESS) status = CVodeRootInit(s.cvode, roots, event_roots);
  if (status == CV_SUCCESS) status = CVodeSetRootDirection(s.cvode, directions.data());
  if (status == CV_SUCCESS) status = CVodeSetErrHandlerFn(s.cvode, silent, nullptr);

  double t = 0.0;
  for (double end : segment_ends(schedule, output)) {
    if (status != CV_SUCCESS) break;
    status = CVodeSetStopTime(s.cvode, end);
    if (status == CV_SUCCESS) status = CVode(s.cvode, end, s.y, &t, CV_NORMAL);
    while (status == CV_ROOT_RETURN) {
      CVodeGetRootInfo(s.cvode, found.data());
      if (found[0] != 0) {
        stop_failed(series, t);
        return series;
      }
      for (std::size_t e = 0; e < probes.size(); ++e) {
        if (found[e + 1] != 0) series.events.push_back({probes[e].name, t});
      }
      status = CVode(s.cvode, end, s.y, &t, CV_NORMAL);
    }
    if (status == CV_TSTOP_RETURN) status = CV_SUCCESS;
    if (status != CV_SUCCESS) break;
    const ElementState y{N_VGetArrayPointer(s.y)[0], N_VGetArrayPointer(s.y)[1]};
    if (is_output_time(end, output)) record(series, model, schedule, end, y);
    // The schedule has a kink at every breakpoint: restart the multistep history there.
    status = CVodeReInit(s.cvode, end, s.y);
  }
  if (status != CV_SUCCESS) {
    {
      series.completed = false;
      series.stop_time_s = t;
      char* name = CVodeGetReturnFlagName(status);  // allocated by SUNDIALS
      series.stop_reason = std::string("CVODE error ") + name;
      free(name);
    }
  }
  return series;
}

}  // namespace suffusion
