// One exponential-midpoint step of the element model: the erosion part is advanced by its
// exact solution m_inf - (m_inf - m_e) exp(-k h) (thesis Eq 6.1 from the current m_e) with k
// and m_inf taken at the midpoint of the step, and the volumetric strain by the midpoint rule;
// the void ratio then follows from the volume balance, so fines and voids stay consistent.
// Exact for the erosion of a rigid soil under a constant gradient, second order otherwise,
// and stable for any k h (no step limit from the erosion rate). Allocates nothing.
#pragma once

#include <cmath>

#include "suffusion/predictor/element_model.hpp"

namespace suffusion {

template <class GradientAt>
ElementState exponential_step(const ElementModel& model, const ElementState& y, double t, double h,
                              const GradientAt& gradient_at) {
  const auto volumetric_strain = [&](const ElementState& s) { return model.volumetric_strain(s); };
  const auto void_ratio = [&](double m, double eps_v) { return model.void_ratio_from(m, eps_v); };
  const auto strain_rate = [&](const ElementState& s, const ElementState& d) {
    return model.volumetric_strain_rate(s, d);
  };
  auto erosion_update = [&](double mass_loss, double final_loss, double k, double dt) {
    return final_loss - (final_loss - mass_loss) * std::exp(-k * dt);
  };

  // Predictor to the midpoint with the conditions at the start.
  const double i0 = gradient_at(t);
  const ElementResponse r0 = model.response(y, i0);
  const double k0 = model.erosion_rate_constant(y, i0);
  const ElementState d0 = model.derivative(y, i0);
  ElementState mid;
  mid.mass_loss = erosion_update(y.mass_loss, r0.final_mass_loss, k0, 0.5 * h);
  mid.void_ratio = void_ratio(mid.mass_loss, volumetric_strain(y) + 0.5 * h * strain_rate(y, d0));

  // The step with the conditions at the midpoint.
  const double i_mid = gradient_at(t + 0.5 * h);
  const ElementResponse r_mid = model.response(mid, i_mid);
  const double k_mid = model.erosion_rate_constant(mid, i_mid);
  const ElementState d_mid = model.derivative(mid, i_mid);
  ElementState next;
  next.mass_loss = erosion_update(y.mass_loss, r_mid.final_mass_loss, k_mid, h);
  next.void_ratio = void_ratio(next.mass_loss, volumetric_strain(y) + h * strain_rate(mid, d_mid));
  return next;
}

}  // namespace suffusion
