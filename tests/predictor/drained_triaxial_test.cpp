// Drained triaxial compression with the critical-state model (thesis §6.6 behaviour):
// dense samples peak, soften and dilate; loose samples harden and contract; both end on the
// critical state (eta -> M_c, e -> e_c(p')) at large strain; strength against fines content
// has its minimum near f_c = 0.35 (thesis §6.6: "decreases ... when f_c0 < 35 %, increases
// ... when f_c0 > 35 %"); erosion lowers the peak strength of dense samples and raises
// that of loose ones.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "suffusion/predictor/drained_triaxial.hpp"

namespace suffusion {
namespace {

const CriticalStateParams params = thesis_table_6_4_critical_state();
constexpr double confining_Pa = 100e3;

std::vector<TriaxialPoint> shear(double e0, double f_c, double strain = 0.25, int steps = 5000) {
  return drained_triaxial(params, SoilState{e0, f_c, confining_Pa, 0.0}, strain, steps);
}

double peak_q(const std::vector<TriaxialPoint>& curve) {
  return std::max_element(curve.begin(), curve.end(), [](const auto& a, const auto& b) {
           return a.deviatoric_stress_Pa < b.deviatoric_stress_Pa;
         })->deviatoric_stress_Pa;
}

// Every point of the curve: the start and one per step, 5000 steps to eps_a = 0.25.
TEST(DrainedTriaxial, RadialStressStaysConstant) {
  const std::vector<TriaxialPoint> curve = shear(0.45, 0.35);
  ASSERT_EQ(curve.size(), 5001u);
  EXPECT_NEAR(curve.back().axial_strain, 0.25, 1e-12);
  for (const TriaxialPoint& p : curve) {
    const double radial = p.mean_stress_Pa - p.deviatoric_stress_Pa / 3.0;
    ASSERT_NEAR(radial, confining_Pa, 1e-6 * confining_Pa) << "eps_a = " << p.axial_strain;
  }
}

TEST(DrainedTriaxial, DenseSamplePeaksSoftensAndDilates) {
  const auto curve = shear(0.43, 0.35);
  EXPECT_GT(peak_q(curve), 1.05 * curve.back().deviatoric_stress_Pa);  // softening after the peak
  double max_contraction = 0.0;
  for (const auto& p : curve) max_contraction = std::max(max_contraction, p.volumetric_strain);
  EXPECT_GT(max_contraction, 0.0);              // contracts first
  EXPECT_LT(curve.back().volumetric_strain, 0.0);  // then dilates past its initial volume
}

TEST(DrainedTriaxial, LooseSampleHardensAndContracts) {
  const auto curve = shear(0.55, 0.35);
  for (std::size_t k = 1; k < curve.size(); ++k) {
    ASSERT_GE(curve[k].deviatoric_stress_Pa, curve[k - 1].deviatoric_stress_Pa) << k;
    ASSERT_GE(curve[k].volumetric_strain, curve[k - 1].volumetric_strain) << k;
  }
  EXPECT_GT(curve.back().volumetric_strain, 0.0);
}

// Independent of the path: at 200 % nominal strain both end on the critical state line,
// eta within 0.2 % of M_c and e within 0.002 of e_c(p').
TEST(DrainedTriaxial, BothEndOnTheCriticalState) {
  const double m_c = stress_ratio_from_friction_angle(params.critical_friction_angle);
  for (double e0 : {0.43, 0.55}) {
    const TriaxialPoint end = shear(e0, 0.35, 2.0, 20000).back();
    const SoilState s{end.void_ratio, 0.35, end.mean_stress_Pa, end.deviatoric_stress_Pa};
    EXPECT_NEAR(end.deviatoric_stress_Pa / end.mean_stress_Pa / m_c, 1.0, 2e-3) << "e0 = " << e0;
    EXPECT_NEAR(end.void_ratio, critical_void_ratio(params, s), 2e-3) << "e0 = " << e0;
  }
}

TEST(DrainedTriaxial, StrengthAgainstFinesContentHasItsMinimumNearThirtyFivePercent) {
  const double q15 = peak_q(shear(0.45, 0.15));
  const double q25 = peak_q(shear(0.45, 0.25));
  const double q35 = peak_q(shear(0.45, 0.35));
  const double q40 = peak_q(shear(0.45, 0.40));
  const double q50 = peak_q(shear(0.45, 0.50));
  EXPECT_GT(q15, q25);
  EXPECT_GT(q25, q35);
  EXPECT_GT(q50, q40);
  EXPECT_LT(std::fabs(q40 - q35), 0.02 * q35);  // the flat bottom lies between 35 and 40 %
}

// Erosion of 30 % of the fines: e rises, f_c falls (volumes of the solids). As in thesis
// Fig 6.17, the dense samples (e_0 = 0.43, 0.45, 0.47) lose peak strength and the loose one
// (0.49) gains; so does 0.51. The changes are small (-2.7 % to +0.5 %, against the thesis'
// -30 % for e_0 = 0.43): docs/critical-state-model.md.
TEST(DrainedTriaxial, ErosionLowersDensePeaksAndRaisesLooseOnes) {
  const double f_c0 = 0.35, lost = 0.3 * f_c0;
  auto after_erosion = [&](double e0) {
    return peak_q(shear((e0 + lost) / (1 - lost), f_c0 * 0.7 / (1 - lost)));
  };
  for (double e0 : {0.43, 0.45, 0.47}) {
    EXPECT_LT(after_erosion(e0), peak_q(shear(e0, f_c0))) << "dense e0 = " << e0;
  }
  for (double e0 : {0.49, 0.51}) {
    EXPECT_GT(after_erosion(e0), peak_q(shear(e0, f_c0))) << "loose e0 = " << e0;
  }
}

}  // namespace
}  // namespace suffusion
