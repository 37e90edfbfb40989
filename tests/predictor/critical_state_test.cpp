// The fines-dependent critical-state model: its equations at hand-computed points, the
// general-stress form against the triaxial model and under rotation, and the constant-stress
// strains of erosion (thesis Eqs 6.31-6.43).
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>

#include "suffusion/predictor/critical_state.hpp"
#include "suffusion/predictor/critical_state_tensor.hpp"

namespace suffusion {
namespace {

const CriticalStateParams params = thesis_table_6_4_critical_state();
constexpr double pi = 3.141592653589793238462643383279502884;

TEST(CriticalState, TableParametersPassTheirChecks) {
  EXPECT_FALSE(check(params).has_value());
  CriticalStateParams bad = params;
  bad.critical_friction_angle = 2.0;
  ASSERT_TRUE(check(bad).has_value());
  EXPECT_STREQ(check(bad)->parameter, "soil.critical_friction_angle_rad");
  EXPECT_STREQ(check(bad)->key, "critical_state.phi_c");
  EXPECT_STREQ(check(SoilState{0.5, 1.0, 1e5, 0})->parameter, "fines_content");
  EXPECT_STREQ(check(SoilState{0.5, 0.3, -1.0, 0})->parameter, "mean_stress_Pa");
}

TEST(CriticalState, HardinModuliEq631And632) {
  const SoilState s{0.53, 0.35, 50.0e3, 0.0};
  const double factor = std::pow(2.97 - 0.53, 2) / 1.53 * std::pow(50.0e3 / 101325.0, 0.95);
  const ElasticModuli m = elastic_moduli(params, s);
  EXPECT_NEAR(m.bulk_Pa, 50.0e6 * factor, 1e-6);
  EXPECT_NEAR(m.shear_Pa, 16.7e6 * factor, 1e-6);
}

TEST(CriticalState, CriticalVoidRatioLimitsOfEq640) {
  // Far from the threshold the tanh weights are 1 and 0 to within 1e-5.
  EXPECT_NEAR(critical_void_ratio_reference(params, 0.0), 0.776, 1e-5);
  const double r_d = params.size_ratio;
  EXPECT_NEAR(critical_void_ratio_reference(params, 0.999), 0.87 * (0.999 + 0.001 / std::pow(r_d, 0.474)),
              1e-5);
  // At the threshold both skeletons weigh one half.
  const double f = params.threshold_fines_content;
  EXPECT_NEAR(critical_void_ratio_reference(params, f),
              0.5 * (0.776 * (1 - f) + 0.751 * f) + 0.5 * 0.87 * (f + (1 - f) / std::pow(r_d, 0.474)),
              1e-14);
  // Eq 6.33: the CSL falls with p'.
  const SoilState low{0.5, 0.35, 50e3, 0};
  const SoilState high{0.5, 0.35, 400e3, 0};
  EXPECT_NEAR(critical_void_ratio(params, low) - critical_void_ratio(params, high),
              0.03 * (std::pow(400e3 / 101325.0, 0.45) - std::pow(50e3 / 101325.0, 0.45)), 1e-14);
}

TEST(CriticalState, StrengthRatiosEq634To637) {
  const double m_c = 6.0 * std::sin(40.5 * pi / 180) / (3.0 - std::sin(40.5 * pi / 180));
  EXPECT_NEAR(stress_ratio_from_friction_angle(40.5 * pi / 180), m_c, 1e-15);
  SoilState at_critical{0.0, 0.35, 100e3, 0};
  at_critical.void_ratio = critical_void_ratio(params, at_critical);
  const StrengthRatios critical = strength_ratios(params, at_critical);
  EXPECT_NEAR(critical.peak, m_c, 1e-12);
  EXPECT_NEAR(critical.phase_transition, m_c, 1e-12);
  SoilState dense = at_critical;
  dense.void_ratio -= 0.05;
  EXPECT_GT(strength_ratios(params, dense).peak, m_c);              // dense: above critical
  EXPECT_LT(strength_ratios(params, dense).phase_transition, m_c);  // and dilates earlier
  const double tan_p = at_critical.void_ratio / dense.void_ratio * std::tan(40.5 * pi / 180);
  EXPECT_NEAR(strength_ratios(params, dense).peak, stress_ratio_from_friction_angle(std::atan(tan_p)), 1e-12);
}

// The analytic slopes against central differences (step 1e-6; relative error <= 1e-7) at
// states across the transition of Eq 6.40 and on both sides of the critical state.
TEST(CriticalState, SlopesMatchCentralDifferences) {
  constexpr double h = 1e-6;
  const auto close = [](double analytic, double numeric) {
    return std::fabs(analytic - numeric) <= 1e-7 * std::max(1.0, std::fabs(numeric));
  };
  for (double f_c : {0.05, 0.25, 0.30, 0.33, 0.35, 0.5, 0.9}) {
    const double numeric =
        (critical_void_ratio_reference(params, f_c + h) - critical_void_ratio_reference(params, f_c - h)) / (2 * h);
    EXPECT_PRED2(close, critical_void_ratio_reference_slope(params, f_c), numeric) << "f_c = " << f_c;
    for (double e : {0.40, 0.53, 0.80}) {
      const SoilState s{e, f_c, 83e3, 100e3};
      const auto at = [&](double de, double df) { return SoilState{e + de, f_c + df, 83e3, 100e3}; };
      const ElasticModuli slope = elastic_moduli_void_ratio_slope(params, s);
      EXPECT_PRED2(close, slope.bulk_Pa,
                   (elastic_moduli(params, at(h, 0)).bulk_Pa - elastic_moduli(params, at(-h, 0)).bulk_Pa) / (2 * h));
      EXPECT_PRED2(close, slope.shear_Pa,
                   (elastic_moduli(params, at(h, 0)).shear_Pa - elastic_moduli(params, at(-h, 0)).shear_Pa) / (2 * h));
      const PeakRatioSlopes peak = peak_ratio_slopes(params, s);
      EXPECT_DOUBLE_EQ(peak.ratios.peak, strength_ratios(params, s).peak);
      EXPECT_DOUBLE_EQ(peak.ratios.phase_transition, strength_ratios(params, s).phase_transition);
      EXPECT_PRED2(close, peak.peak_by_void_ratio,
                   (strength_ratios(params, at(h, 0)).peak - strength_ratios(params, at(-h, 0)).peak) / (2 * h))
          << "e = " << e << ", f_c = " << f_c;
      EXPECT_PRED2(close, peak.peak_by_fines_content,
                   (strength_ratios(params, at(0, h)).peak - strength_ratios(params, at(0, -h)).peak) / (2 * h))
          << "e = " << e << ", f_c = " << f_c;
    }
  }
}

TEST(CriticalState, DilatancyEq638) {
  EXPECT_DOUBLE_EQ(dilatancy(params, 0.0, 1.6), 0.0);  // no shear, no shear-induced volume change
  EXPECT_NEAR(dilatancy(params, 0.8, 1.6), 0.35 * 0.8 * (1.0 - std::exp(-18.0 * 0.8)), 1e-15);
  EXPECT_LT(dilatancy(params, 1.8, 1.6), 0.0);  // above M_pt: dilation
}

// The general form reduces exactly to the invariant model in triaxial conditions.
TEST(CriticalStateTensor, TriaxialReduction) {
  const double sigma_a = 180e3, sigma_r = 100e3;
  const Eigen::Matrix3d sigma = Eigen::Vector3d(sigma_a, sigma_r, sigma_r).asDiagonal();
  const double d_a = 1e-4, d_r = -3e-5;
  const Eigen::Matrix3d d_strain = Eigen::Vector3d(d_a, d_r, d_r).asDiagonal();
  const Eigen::Matrix3d d_sigma = stress_increment(params, sigma, 0.5, 0.35, d_strain);

  const SoilState s{0.5, 0.35, (sigma_a + 2 * sigma_r) / 3, sigma_a - sigma_r};
  const InvariantTangent t = invariant_tangent(params, s);
  const double d_v = d_a + 2 * d_r, d_d = 2.0 * (d_a - d_r) / 3.0;
  const double dp = t.p_v * d_v + t.p_d * d_d;
  const double dq = t.q_v * d_v + t.q_d * d_d;
  const double scale = std::fabs(dp) + std::fabs(dq);
  EXPECT_NEAR(d_sigma(0, 0), dp + 2.0 * dq / 3.0, 1e-12 * scale);
  EXPECT_NEAR(d_sigma(1, 1), dp - dq / 3.0, 1e-12 * scale);
  EXPECT_NEAR(d_sigma(2, 2), dp - dq / 3.0, 1e-12 * scale);
  EXPECT_NEAR(d_sigma(0, 1), 0.0, 1e-12 * scale);
  const StressInvariants inv = invariants(sigma);
  EXPECT_NEAR(inv.mean_stress_Pa, s.mean_stress_Pa, 1e-9);
  EXPECT_NEAR(inv.deviatoric_stress_Pa, s.deviatoric_stress_Pa, 1e-9);
}

// Rotating stress and strain increment together rotates the stress increment (objectivity).
TEST(CriticalStateTensor, RotatesWithTheFrame) {
  Eigen::Matrix3d sigma;
  sigma << 150e3, 12e3, -5e3, 12e3, 110e3, 8e3, -5e3, 8e3, 95e3;
  Eigen::Matrix3d d_strain;
  d_strain << 1e-4, 2e-5, 0, 2e-5, -3e-5, 1e-5, 0, 1e-5, -2e-5;
  const Eigen::Matrix3d r =
      Eigen::AngleAxisd(0.7, Eigen::Vector3d(1, 2, 3).normalized()).toRotationMatrix();
  const Eigen::Matrix3d rotated =
      stress_increment(params, r * sigma * r.transpose(), 0.5, 0.35, r * d_strain * r.transpose());
  const Eigen::Matrix3d expected = r * stress_increment(params, sigma, 0.5, 0.35, d_strain) * r.transpose();
  EXPECT_LE((rotated - expected).norm(), 1e-9 * expected.norm());
}

// Held to the peak strength: a stress beyond q = M_p p' keeps its p' and the direction of its
// deviator and lands on the strength (mobilising all of it); one within is left as it is. Below
// the floor (here 1 kPa) the strength is the floor's, M_p p'_floor.
TEST(CriticalStateTensor, StressBeyondThePeakStrengthIsHeldToIt) {
  const double e = 0.75, f_c = 0.2;  // loose after erosion
  Eigen::Matrix3d within;
  within << 110e3, 8e3, 0, 8e3, 90e3, 0, 0, 0, 100e3;
  const StressInvariants before = invariants(within);
  const double m_p = strength_ratios(params, SoilState{e, f_c, before.mean_stress_Pa, 0.0}).peak;
  EXPECT_LT(before.deviatoric_stress_Pa, m_p * before.mean_stress_Pa);
  EXPECT_EQ(within_peak_strength(params, within, e, f_c, 1e3), within);
  EXPECT_NEAR(mobilised_strength(params, within, e, f_c, 1e3),
              before.deviatoric_stress_Pa / (m_p * before.mean_stress_Pa), 1e-14);

  const Eigen::Matrix3d identity = Eigen::Matrix3d::Identity();
  const Eigen::Matrix3d deviator = within - before.mean_stress_Pa * identity;
  const Eigen::Matrix3d beyond = before.mean_stress_Pa * identity + 20.0 * deviator;
  ASSERT_GT(invariants(beyond).deviatoric_stress_Pa, m_p * before.mean_stress_Pa);
  const Eigen::Matrix3d held = within_peak_strength(params, beyond, e, f_c, 1e3);
  const StressInvariants after = invariants(held);
  EXPECT_NEAR(after.mean_stress_Pa, before.mean_stress_Pa, 1e-9);
  EXPECT_NEAR(after.deviatoric_stress_Pa, m_p * before.mean_stress_Pa, 1e-9);
  const Eigen::Matrix3d held_deviator = held - after.mean_stress_Pa * identity;
  EXPECT_LE((held_deviator / held_deviator.norm() - deviator / deviator.norm()).norm(), 1e-12);
  EXPECT_NEAR(mobilised_strength(params, held, e, f_c, 1e3), 1.0, 1e-12);

  // p' = 0: the deviator (22 kPa) held to the floor's strength, p' unchanged; the mobilised
  // share taken at the floor too.
  const Eigen::Matrix3d unconfined = deviator;
  const double m_p_floor = strength_ratios(params, SoilState{e, f_c, 1e3, 0.0}).peak;
  EXPECT_NEAR(mobilised_strength(params, unconfined, e, f_c, 1e3), before.deviatoric_stress_Pa / (m_p_floor * 1e3),
              1e-12);
  const Eigen::Matrix3d held_unconfined = within_peak_strength(params, unconfined, e, f_c, 1e3);
  EXPECT_NEAR(invariants(held_unconfined).mean_stress_Pa, 0.0, 1e-9);
  EXPECT_NEAR(invariants(held_unconfined).deviatoric_stress_Pa, m_p_floor * 1e3, 1e-9);
  const Eigen::Matrix3d small = 1e-2 * deviator;  // 0.22 kPa: within the floor's strength
  EXPECT_EQ(within_peak_strength(params, small, e, f_c, 1e3), small);
}

// Eqs 6.41-6.43: at constant stresses, erosion (e up, f_c down) strains the sample, more at a
// higher stress ratio; an unchanged state gives no strain.
TEST(CriticalState, ConstantStressStrainsOfErosion) {
  const double eroded = 0.35 * 0.1;  // 10 % of the fines, as a fraction of the solids
  auto before = [](double q) { return SoilState{0.53, 0.35, 50e3 + q / 3, q}; };
  auto after = [&](double q) {
    return SoilState{(0.53 + eroded) / (1 - eroded), 0.35 * 0.9 / (1 - eroded), 50e3 + q / 3, q};
  };
  const StrainIncrement none = constant_stress_strain_increment(params, before(50e3), before(50e3));
  EXPECT_DOUBLE_EQ(none.shear, 0.0);
  EXPECT_DOUBLE_EQ(none.volumetric, 0.0);
  const StrainIncrement low = constant_stress_strain_increment(params, before(50e3), after(50e3));
  const StrainIncrement high = constant_stress_strain_increment(params, before(100e3), after(100e3));
  EXPECT_GT(low.shear, 0.0);
  EXPECT_GT(high.shear, low.shear);
  EXPECT_GT(high.volumetric, 0.0);  // softening compacts the sample
  // Past the peak stress ratio the sample has failed: reported as infinite strain.
  EXPECT_TRUE(std::isinf(constant_stress_strain_increment(params, before(150e3), after(150e3)).shear));
}

}  // namespace
}  // namespace suffusion
