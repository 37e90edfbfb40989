// One step of the two-stage Rosenbrock method ROS2 (Verwer, Spee, Blom & Hundsdorfer 1999,
// SIAM J. Sci. Comput. 20) on the element model:
//   (I - g h J) k1 = f(t, z)
//   (I - g h J) k2 = f(t + h, z + h k1) - 2 k1
//   z_next = z + h (3 k1 + k2) / 2,        g = 1 + 1/sqrt(2)
// L-stable, so it needs no step cut on stiff erosion, and second order for any J (a W-method),
// so the difference Jacobian and the time dependence of the gradient, which J leaves out,
// keep the order.
//
// It steps z = (m_e, eps_v) rather than (m_e, e), and takes e from the volume balance: the
// balance between eroded fines and voids is not linear in (m_e, e), and in those variables a
// large step on the stiff CFD-DEM set lands on a wrong equilibrium (e = 0.23 instead of 0.60).
// J_z is differenced in z directly: transforming ElementModel::jacobian by T = dz/dy would
// drop the term (dT/dy) f, which is as large as what is kept (the fines and void terms of
// d eps_v/dt cancel), and the first step would then strain the sample by 23 %.
// Two 2x2 solves with one factorisation; allocates nothing.
#pragma once

#include "suffusion/predictor/element_model.hpp"

namespace suffusion {

inline constexpr double ros2_gamma = 1.0 + 0.70710678118654752440;
inline constexpr double rosenbrock_mass_loss_step = 1e-5;
inline constexpr double rosenbrock_strain_step = 1e-7;

template <class GradientAt>
ElementState rosenbrock_step(const ElementModel& model, const ElementState& y, double t, double h,
                             const GradientAt& gradient_at) {
  const double i0 = gradient_at(t);

  struct Z {
    double mass_loss, volumetric_strain;
  };
  const auto state_of = [&](const Z& z) {
    return ElementState{z.mass_loss, model.void_ratio_from(z.mass_loss, z.volumetric_strain)};
  };
  const auto rate = [&](const ElementState& s, double gradient) {
    const ElementState d = model.derivative(s, gradient);
    return Z{d.mass_loss, model.volumetric_strain_rate(s, d)};
  };
  const Z z0{y.mass_loss, model.volumetric_strain(y)};

  // J_z by central differences in z (steps 1e-5 in m_e, 1e-7 in eps_v).
  const auto rate_at = [&](double dm, double de) {
    return rate(state_of({z0.mass_loss + dm, z0.volumetric_strain + de}), i0);
  };
  const Z m_plus = rate_at(rosenbrock_mass_loss_step, 0.0), m_minus = rate_at(-rosenbrock_mass_loss_step, 0.0);
  const Z e_plus = rate_at(0.0, rosenbrock_strain_step), e_minus = rate_at(0.0, -rosenbrock_strain_step);
  const double j00 = (m_plus.mass_loss - m_minus.mass_loss) / (2 * rosenbrock_mass_loss_step);
  const double j01 = (e_plus.mass_loss - e_minus.mass_loss) / (2 * rosenbrock_strain_step);
  const double j10 = (m_plus.volumetric_strain - m_minus.volumetric_strain) / (2 * rosenbrock_mass_loss_step);
  const double j11 = (e_plus.volumetric_strain - e_minus.volumetric_strain) / (2 * rosenbrock_strain_step);

  // W = I - g h J_z, applied inversely by Cramer's rule.
  const double gh = ros2_gamma * h;
  const double w00 = 1.0 - gh * j00, w01 = -gh * j01, w10 = -gh * j10, w11 = 1.0 - gh * j11;
  const double determinant = w00 * w11 - w01 * w10;
  const auto solve = [&](double r0, double r1) {
    return Z{(w11 * r0 - w01 * r1) / determinant, (w00 * r1 - w10 * r0) / determinant};
  };

  const Z f1 = rate(y, i0);
  const Z k1 = solve(f1.mass_loss, f1.volumetric_strain);
  const Z f2 = rate(state_of({z0.mass_loss + h * k1.mass_loss, z0.volumetric_strain + h * k1.volumetric_strain}),
                    gradient_at(t + h));
  const Z k2 = solve(f2.mass_loss - 2.0 * k1.mass_loss, f2.volumetric_strain - 2.0 * k1.volumetric_strain);
  return state_of({z0.mass_loss + 0.5 * h * (3.0 * k1.mass_loss + k2.mass_loss),
                   z0.volumetric_strain + 0.5 * h * (3.0 * k1.volumetric_strain + k2.volumetric_strain)});
}

}  // namespace suffusion
