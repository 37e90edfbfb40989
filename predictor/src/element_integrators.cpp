#include "suffusion/predictor/element_integrators.hpp"

#include <cvode/cvode.h>
#include <nvector/nvector_serial.h>
#include <sundials/sundials_context.h>
#include <sunlinsol/sunlinsol_dense.h>
#include <sunmatrix/sunmatrix_dense.h>

#include <algorithm>
#include <cstdlib>
#include <cmath>
#include <memory>

namespace suffusion {

namespace {

// Segment ends: every output time and every breakpoint inside (0, end], sorted, unique.
std::vector<double> segment_ends(const GradientSchedule& schedule, const OutputTimes& out) {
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

bool is_output_time(double t, const OutputTimes& out) {
  const double k = std::round(t / out.interval_s);
  return std::fabs(t - k * out.interval_s) <= 1e-9 * out.interval_s || t == out.end_s;
}

void record(ElementSeries& series, const ElementModel& model, const GradientSchedule& schedule,
            double t, const ElementState& y) {
  const double i = schedule.at(t);
  series.time_s.push_back(t);
  series.gradient.push_back(i);
  series.rows.push_back(model.response(y, i));
}

bool finite(const ElementState& y) { return std::isfinite(y.mass_loss) && std::isfinite(y.void_ratio); }

void stop_failed(ElementSeries& series, double t) {
  series.completed = false;
  series.stop_time_s = t;
  series.stop_reason = "sample failed: the stress ratio reached the peak ratio M_p or the shear "
                       "strain reached the failure strain";
}

}  // namespace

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

namespace {

struct CvodeData {
  const ElementModel* model;
  const GradientSchedule* schedule;
  long* evaluations;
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

// g(t, y) = failure margin: CVODE stops where it crosses zero.
int failure_root(sunrealtype, N_Vector y, sunrealtype* g, void* user) {
  const sunrealtype* v = N_VGetArrayPointer(y);
  g[0] = static_cast<CvodeData*>(user)->model->failure_margin(ElementState{v[0], v[1]});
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
                              const OutputTimes& output, double relative_tolerance,
                              double absolute_tolerance) {
  ElementSeries series;
  ElementState y0 = model.initial_state();
  record(series, model, schedule, 0.0, y0);
  CvodeData data{&model, &schedule, &series.evaluations};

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
  if (status == CV_SUCCESS) status = CVodeRootInit(s.cvode, 1, failure_root);
  if (status == CV_SUCCESS) status = CVodeSetErrHandlerFn(s.cvode, silent, nullptr);

  double t = 0.0;
  for (double end : segment_ends(schedule, output)) {
    if (status != CV_SUCCESS) break;
    status = CVodeSetStopTime(s.cvode, end);
    if (status == CV_SUCCESS) status = CVode(s.cvode, end, s.y, &t, CV_NORMAL);
    if (status == CV_ROOT_RETURN) {
      stop_failed(series, t);
      return series;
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
