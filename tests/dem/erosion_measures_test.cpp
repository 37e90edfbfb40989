// The measures of the suffusion test on series with known answers: the critical time of the
// thesis §3.3.3 rule in its cases, and lambda_e of Eq 4.6 recovered from a series built to obey
// n_hat = lambda_e (1 - phi)(f_c - f_c_final)|q_w| (1e-3, the central differences' error).
#include <gtest/gtest.h>

#include <cmath>

#include "suffusion/dem/erosion_measures.hpp"

namespace suffusion::dem {
namespace {

ErosionSeries ramp(std::size_t rows, double dt) {
  ErosionSeries s;
  for (std::size_t k = 0; k < rows; ++k) {
    s.time_s.push_back(dt * static_cast<double>(k));
    s.gradient.push_back(0.1 + static_cast<double>(k));
  }
  return s;
}

TEST(ErosionMeasures, CriticalTimeIsTheLaterOfFirstLossAndLastlyPositiveSurfaceVelocity) {
  ErosionSeries s = ramp(6, 1.0);
  s.mass_loss_ratio = {0, 0, 0, 0.01, 0.02, 0.03};
  s.surface_velocity_m_s = {-1, -1, 1, 1, 1, 1};
  EXPECT_EQ(critical_time_s(s), 3.0);  // loss starts after the velocity turned
  EXPECT_EQ(critical_gradient(s), 3.1);
  s.surface_velocity_m_s = {-1, 1, -1, -1, 1, 1};
  EXPECT_EQ(critical_time_s(s), 4.0);  // the velocity turned for good after the loss began
  s.surface_velocity_m_s = {1, 1, 1, 1, 1, -1};
  EXPECT_TRUE(std::isnan(critical_time_s(s)));  // ends negative
  s.surface_velocity_m_s = {1, 1, 1, 1, 1, 1};
  s.mass_loss_ratio.assign(6, 0.0);
  EXPECT_TRUE(std::isnan(critical_time_s(s)));  // nothing lost
}

TEST(ErosionMeasures, ErosionConstantOfASeriesThatObeysEquation46) {
  // E(t) = E_inf (1 - exp(-t / tau)) eroded volume per volume, f_c = f_end + a (E_inf - E), phi
  // and q_w constant: n_hat = dE/dt = (E_inf - E) / tau = lambda X with X = (1 - phi)(f_c - f_end)
  // q_w and lambda = 1 / (tau (1 - phi) a q_w). The series runs to 40 tau, so its final f_c is
  // f_end (to exp(-40)), which Eq 4.6 uses for f_c_inf; rows 1/50 tau apart.
  const double tau = 0.5, e_inf = 0.05, a = 2.0, phi = 0.35, q = 2e-3;
  ErosionSeries s = ramp(2001, 40.0 * tau / 2000.0);
  for (const double t : s.time_s) {
    const double eroded = e_inf * (1.0 - std::exp(-t / tau));
    s.eroded_fines_volume_per_volume.push_back(eroded);
    s.mass_loss_ratio.push_back(eroded / e_inf);
    s.surface_velocity_m_s.push_back(t > 0.0 ? 1e-3 : -1e-3);
    s.superficial_velocity_m_s.push_back(q);
    s.porosity.push_back(phi);
    s.fines_content.push_back(0.1 + a * (e_inf - eroded));
  }
  const double lambda = 1.0 / (tau * (1.0 - phi) * a * q);
  EXPECT_NEAR(erosion_constant_1_m(s), lambda, 1e-3 * lambda);
  EXPECT_TRUE(std::isnan(erosion_constant_1_m(ramp(0, 1.0))));
}

}  // namespace
}  // namespace suffusion::dem
