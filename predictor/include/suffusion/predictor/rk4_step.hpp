// One classical Runge-Kutta step of the element model, with the hydraulic gradient given as a
// function of time. Shared by the fixed-step integrator and the C ABI; allocates nothing.
#pragma once

#include "suffusion/predictor/element_model.hpp"

namespace suffusion {

// RK4 is stable on dm/dt = -k m for k h below about 2.78; we keep k h <= 2.
inline constexpr double rk4_stable_rate_step = 2.0;

// The step to take from t toward `end`: at most max_step, within the stability limit of the
// current erosion rate, and landing exactly on `end` when little would be left.
template <class GradientAt>
double rk4_step_size(const ElementModel& model, const ElementState& y, double t, double end,
                     double max_step, const GradientAt& gradient_at) {
  const double k = model.erosion_rate_constant(y, gradient_at(t));
  double h = max_step;
  if (k > 0.0 && rk4_stable_rate_step / k < h) h = rk4_stable_rate_step / k;
  if (t + 1.01 * h >= end) h = end - t;
  return h;
}

template <class GradientAt>
ElementState rk4_step(const ElementModel& model, const ElementState& y, double t, double h,
                      const GradientAt& gradient_at) {
  auto axpy = [](const ElementState& s, double a, const ElementState& d) {
    return ElementState{s.mass_loss + a * d.mass_loss, s.void_ratio + a * d.void_ratio};
  };
  const ElementState k1 = model.derivative(y, gradient_at(t));
  const ElementState k2 = model.derivative(axpy(y, 0.5 * h, k1), gradient_at(t + 0.5 * h));
  const ElementState k3 = model.derivative(axpy(y, 0.5 * h, k2), gradient_at(t + 0.5 * h));
  const ElementState k4 = model.derivative(axpy(y, h, k3), gradient_at(t + h));
  return {y.mass_loss + h / 6.0 * (k1.mass_loss + 2.0 * k2.mass_loss + 2.0 * k3.mass_loss + k4.mass_loss),
          y.void_ratio + h / 6.0 * (k1.void_ratio + 2.0 * k2.void_ratio + 2.0 * k3.void_ratio + k4.void_ratio)};
}

}  // namespace suffusion
