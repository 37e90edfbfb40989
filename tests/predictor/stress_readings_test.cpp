// Stress readings through the C ABI: a step change of sigma'_r or q gives the strain jump of
// thesis Eqs 6.41-6.43, recomputed here from the critical-state functions; eta reaching M_p
// fails the sample (a flag); a forecast over a path with a stress change agrees with stepping.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "suffusion/predictor.h"
#include "suffusion/predictor/critical_state.hpp"

namespace {

using suffusion::SoilState;

struct Handle {
  suffusion_predictor* p = nullptr;
  suffusion_params params{};
  explicit Handle(double deviatoric_Pa) {
    suffusion_default_params(&params);
    params.deviatoric_stress_Pa = deviatoric_Pa;
    EXPECT_EQ(suffusion_create(&params, nullptr, &p, nullptr, 0), SUFFUSION_OK);
  }
  ~Handle() { suffusion_destroy(p); }
};

// -(M_p / G_eta) ln(1 - eta / M_p), G_eta = 3 G / p' (Eq 6.41 at one state).
double shear_potential(const suffusion::CriticalStateParams& soil, const SoilState& s) {
  const double eta = s.deviatoric_stress_Pa / s.mean_stress_Pa;
  const double m_p = suffusion::strength_ratios(soil, s).peak;
  const double g_eta = 3.0 * suffusion::elastic_moduli(soil, s).shear_Pa / s.mean_stress_Pa;
  return -m_p / g_eta * std::log1p(-eta / m_p);
}

// With no flow there is no erosion, so the jump is all there is: q from 50 to 100 kPa at 60 s.
TEST(StressReadings, StepChangeOfQGivesTheJumpOfEqs6_41To6_43) {
  Handle h(50e3);
  const suffusion::CriticalStateParams soil = suffusion::thesis_table_6_4_critical_state();
  const double e0 = h.params.initial_void_ratio;
  const double f_c = h.params.initial_fines_content;
  const SoilState before{e0, f_c, 50e3 + 50e3 / 3.0, 50e3};
  const SoilState after_at_e0{e0, f_c, 50e3 + 100e3 / 3.0, 100e3};

  const double shear_jump = shear_potential(soil, after_at_e0) - shear_potential(soil, before);
  const double elastic_jump = after_at_e0.mean_stress_Pa / suffusion::elastic_moduli(soil, after_at_e0).bulk_Pa -
                              before.mean_stress_Pa / suffusion::elastic_moduli(soil, before).bulk_Pa;
  const double eta = 100e3 / after_at_e0.mean_stress_Pa;
  const double dilatancy =
      suffusion::dilatancy(soil, eta, suffusion::strength_ratios(soil, after_at_e0).phase_transition);
  const double volumetric_jump = elastic_jump + dilatancy * shear_jump;  // Eq 6.42, secant form
  const double e_after = e0 - (1.0 + e0) * volumetric_jump;                // Eq 6.43
  const SoilState after{e_after, f_c, after_at_e0.mean_stress_Pa, 100e3};

  suffusion_output out;
  const suffusion_reading r{60.0, 0.0, 50e3, 100e3};
  ASSERT_EQ(suffusion_step(h.p, &r, &out), SUFFUSION_OK);
  EXPECT_EQ(out.mass_loss_ratio, 0.0);
  EXPECT_EQ(out.deviatoric_stress_Pa, 100e3);
  EXPECT_NEAR(out.void_ratio, e_after, 1e-14);
  EXPECT_NEAR(out.volumetric_strain, volumetric_jump, 1e-14);
  // Eq 6.41 telescopes: eps_d is the potential now less the potential at the start.
  EXPECT_NEAR(out.shear_strain, shear_potential(soil, after) - shear_potential(soil, before), 1e-14);
  EXPECT_GT(out.shear_strain, 0.0);
  EXPECT_GT(volumetric_jump, 0.0);  // more load compresses this loose sample
  EXPECT_EQ(out.flags & SUFFUSION_FLAG_FAILED, 0u);
}

TEST(StressReadings, SameStressesLeaveTheStateAsIs) {
  Handle h(100e3);
  suffusion_output out;
  const suffusion_reading r{60.0, 0.0, 50e3, 100e3};
  ASSERT_EQ(suffusion_step(h.p, &r, &out), SUFFUSION_OK);
  EXPECT_EQ(out.void_ratio, h.params.initial_void_ratio);
  EXPECT_EQ(out.shear_strain, 0.0);
}

TEST(StressReadings, StressRatioAtThePeakFailsTheSample) {
  Handle h(100e3);
  suffusion_output out;
  const suffusion_reading overload{60.0, 0.5, 50e3, 400e3};  // eta = 400 / 183 = 2.2 > M_p
  ASSERT_EQ(suffusion_step(h.p, &overload, &out), SUFFUSION_OK);
  EXPECT_NE(out.flags & SUFFUSION_FLAG_FAILED, 0u);
  const suffusion_reading relieved{120.0, 0.5, 50e3, 100e3};
  ASSERT_EQ(suffusion_step(h.p, &relieved, &out), SUFFUSION_OK);
  EXPECT_NE(out.flags & SUFFUSION_FLAG_FAILED, 0u) << "a failed sample stays failed";
}

// A forecast applies the stresses of its path points as stepping does.
TEST(StressReadings, ForecastOverAStressChangeAgreesWithStepping) {
  Handle forecaster(50e3), stepper(50e3);
  const suffusion_reading path[] = {{1200.0, 1.0, 50e3, 50e3}, {2400.0, 1.5, 60e3, 120e3}};
  std::vector<suffusion_output> forecast(41);
  size_t written = 0;
  ASSERT_EQ(suffusion_forecast(forecaster.p, path, 2, 2400.0, 60.0, forecast.data(), forecast.size(),
                               &written),
            SUFFUSION_OK);
  ASSERT_EQ(written, 41u);
  for (std::size_t k = 1; k < written; ++k) {
    const double t = 60.0 * static_cast<double>(k);
    const bool second = t > 1200.0;
    const double i = second ? 1.0 + 0.5 * (t - 1200.0) / 1200.0 : t / 1200.0;
    const suffusion_reading r{t, i, t < 2400.0 ? 50e3 : 60e3, t < 2400.0 ? 50e3 : 120e3};
    suffusion_output out;
    ASSERT_EQ(suffusion_step(stepper.p, &r, &out), SUFFUSION_OK);
    ASSERT_NEAR(out.mass_loss_ratio, forecast[k].mass_loss_ratio, 1e-12) << t;
    ASSERT_NEAR(out.axial_strain, forecast[k].axial_strain, 1e-12) << t;
  }
  EXPECT_EQ(forecast.back().deviatoric_stress_Pa, 120e3);
  EXPECT_GT(forecast.back().shear_strain, forecast[39].shear_strain);
}

}  // namespace
