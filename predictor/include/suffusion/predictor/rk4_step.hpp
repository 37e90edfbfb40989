// One classical Runge-Kutta step of the element model, with the hydraulic gradient given as a
// function of time. Shared by the fixed-step integrator and the C ABI; allocates nothing.
#pragma once

#include "suffusion/predictor/element_model.hpp"

namespace suffusion {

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
