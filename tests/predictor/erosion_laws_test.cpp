// The erosion laws: the exact update against numerical integration of Eq 6.18, the trends the
// thesis text requires of Eq 6.2, the unit readings chosen for Tables 6.3 and 6.4, the
// residual-fines and Uzuoka-Borja laws, the permeability laws against hand-computed values,
// and parameter checks.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "suffusion/predictor/conventions.hpp"
#include "suffusion/predictor/erosion_residual_fines.hpp"
#include "suffusion/predictor/erosion_thesis.hpp"
#include "suffusion/predictor/erosion_uzuoka.hpp"
#include "suffusion/predictor/permeability.hpp"

namespace suffusion {
namespace {

using units::centimetre_per_second;
using units::kilopascal;
using units::minute;

// Darcy velocity k0 i with the Table 6.2 permeability read in m/s (see erosion_thesis.hpp).
constexpr double table_6_2_k0_m_s = 2.1e-3;

ErosionConditions dem_conditions(double gradient, double p_kPa = 50.0, double eta = 0.0) {
  return {table_6_2_k0_m_s * gradient, p_kPa * kilopascal, eta,
          thesis_table_6_3_peak_stress_ratio};
}

TEST(ThesisErosion, ExactUpdateMatchesRungeKuttaIntegrationOfEq618) {
  const ThesisErosionParams p = thesis_table_6_3_cfd_dem();
  const ErosionConditions c = dem_conditions(4.0, 100.0, 0.3);
  const double t_end = 2.0;  // s, about ten time constants
  const int steps = 20000;
  const double h = t_end / steps;
  double m = 0.0;
  for (int k = 0; k < steps; ++k) {  // classical RK4 on dm/dt = k (m_inf - m)
    const double k1 = mass_loss_rate(p, c, m);
    const double k2 = mass_loss_rate(p, c, m + 0.5 * h * k1);
    const double k3 = mass_loss_rate(p, c, m + 0.5 * h * k2);
    const double k4 = mass_loss_rate(p, c, m + h * k3);
    m += h / 6.0 * (k1 + 2.0 * k2 + 2.0 * k3 + k4);
  }
  EXPECT_NEAR(advance_mass_loss(p, c, 0.0, t_end), m, 1e-12);
  // From zero it is Eq 6.1.
  const double m_inf = final_mass_loss(p, c);
  EXPECT_NEAR(advance_mass_loss(p, c, 0.0, 0.3), m_inf * (1.0 - std::exp(-rate_constant(p, c) * 0.3)),
              1e-15);
}

TEST(ThesisErosion, UpdatesCompose) {
  const ThesisErosionParams p = thesis_table_6_3_cfd_dem();
  const ErosionConditions c = dem_conditions(8.0);
  const double once = advance_mass_loss(p, c, 0.01, 0.7);
  const double twice = advance_mass_loss(p, c, advance_mass_loss(p, c, 0.01, 0.3), 0.4);
  EXPECT_NEAR(once, twice, 1e-15);
}

TEST(ThesisErosion, FinalLossRisesWithVelocityTowardItsCeiling) {
  for (const ThesisErosionParams& p : {thesis_table_6_3_cfd_dem(), thesis_table_6_4_laboratory()}) {
    ErosionConditions c{0.0, 50.0 * kilopascal, 0.0, 1.7};
    double previous = final_mass_loss(p, c);
    for (double v = 1e-4; v < 3.0 * p.critical_velocity_m_s && previous < 1.0; v *= 1.5) {
      c.seepage_velocity_m_s = v;
      const double m_inf = final_mass_loss(p, c);
      EXPECT_TRUE(m_inf > previous || m_inf == 1.0) << "v = " << v;
      previous = m_inf;
    }
    c.seepage_velocity_m_s = 1.0;  // far above v_fc: the onset term is 1 to rounding
    // The ceiling at p' = p_ref, eta = 0, or all the fines (m_inf <= 1).
    const double ceiling = std::min(1.0, p.max_final_loss * std::exp(p.stress_coefficient));
    EXPECT_NEAR(final_mass_loss(p, c), ceiling, 1e-12 * ceiling);
  }
}

TEST(ThesisErosion, MoreLossAtHigherStressRatioLessAtHigherMeanStress) {
  const ThesisErosionParams p = thesis_table_6_3_cfd_dem();
  EXPECT_GT(final_mass_loss(p, dem_conditions(4, 50, 0.75)), final_mass_loss(p, dem_conditions(4, 50, 0.3)));
  EXPECT_GT(final_mass_loss(p, dem_conditions(4, 50, 0.3)), final_mass_loss(p, dem_conditions(4, 50, 0.0)));
  EXPECT_LT(final_mass_loss(p, dem_conditions(4, 200)), final_mass_loss(p, dem_conditions(4, 100)));
  EXPECT_LT(final_mass_loss(p, dem_conditions(4, 100)), final_mass_loss(p, dem_conditions(4, 50)));
}

// The unit reading of Table 6.3 (v_f in m/s for lambda_e): CFD-DEM runs level off within their
// 8.5 s; and the onset at v_fc: almost nothing at i = 2, a jump from i = 3 to i = 4.
TEST(ThesisErosion, Table63ReadingLevelsOffWithinTheSimulatedTime) {
  const ThesisErosionParams p = thesis_table_6_3_cfd_dem();
  for (double i : {3.0, 4.0, 8.0, 12.0}) {
    const double k = rate_constant(p, dem_conditions(i));
    EXPECT_GT(1.0 - std::exp(-k * 8.5), 0.99) << "i = " << i;  // 99 % of m_inf by 8.5 s
    EXPECT_LT(1.0 - std::exp(-k * 0.1), 0.99) << "i = " << i;  // yet not instantly
  }
  const double m2 = final_mass_loss(p, dem_conditions(2));
  const double m3 = final_mass_loss(p, dem_conditions(3));
  const double m4 = final_mass_loss(p, dem_conditions(4));
  EXPECT_LT(m2, 0.01);         // below 1 % of the fines: no visible loss
  EXPECT_GT(m4 - m3, m3 - m2);  // the jump is between 3 and 4
}

// The unit reading of Table 6.4 (v_f in cm/s, t in minutes): with the laboratory permeability
// 7.5e-5 m/s, time constants at gradients 1 to 10 lie between 5 min and 10 h, the scale of
// the 10-min stages and 5-h tests. (Read with v_f in m/s they would be 63 h at i = 1.)
TEST(ThesisErosion, Table64ReadingGivesLaboratoryTimeScales) {
  const ThesisErosionParams p = thesis_table_6_4_laboratory();
  for (double i : {1.0, 2.0, 5.0, 10.0}) {
    const ErosionConditions c{7.5e-5 * i, 50.0 * kilopascal, 0.0, 1.7};
    const double tau_s = 1.0 / rate_constant(p, c);
    EXPECT_GT(tau_s, 5.0 * minute) << "i = " << i;
    EXPECT_LT(tau_s, 600.0 * minute) << "i = " << i;
  }
  // The table's rate in its own units: k = 1/min * (v in cm/s)^0.87 at v = 1 cm/s is 1/min.
  const ErosionConditions one{1.0 * centimetre_per_second, 50.0 * kilopascal, 0.0, 1.7};
  EXPECT_NEAR(rate_constant(p, one), 1.0 / minute, 1e-15);
}

TEST(ThesisErosion, FinalLossNeverExceedsAllTheFines) {
  const ThesisErosionParams p = thesis_table_6_4_laboratory();  // m_0 = 3.84
  const ErosionConditions fast{1.0, 50.0 * kilopascal, 0.0, 1.7};
  EXPECT_EQ(final_mass_loss(p, fast), 1.0);
  EXPECT_EQ(mass_loss_rate_derivatives(p, fast, 0.5).seepage_velocity,
            0.0 + p.velocity_exponent * rate_constant(p, fast) / 1.0 * 0.5);  // only through k
}

// Table 6.3 at i = 4 (v_f = 2.1e-3 * 4 = 8.4e-3 m/s), p' = p_ref = 50 kPa, eta = 0, by hand:
//   k     = 178.5 * (8.4e-3)^0.75 * 1^0.2 = 178.5 * 0.0277466 = 4.952765 1/s
//   g     = 1 / (1 + exp(-830 (8.4e-3 - 8e-3))) = 1 / (1 + exp(-0.332)) = 0.5822459
//   m_inf = 0.187 * exp(-0.15 * 1 + 0.4 * 0) * g = 0.187 * 0.8607080 * 0.5822459 = 0.09371387
//   n_hat = f_c0 k (m_inf - m_e) at m_e = m_inf / 2, f_c0 = 0.35: 0.35 * 4.952765 * 0.04685694
//         = 0.08122498 1/s, positive (erosion).
// The values are carried to 10 digits: relative tolerance 1e-9.
TEST(ThesisErosion, ExchangeRateIsPositiveWhileErodibleFinesRemain) {
  const ThesisErosionParams p = thesis_table_6_3_cfd_dem();
  const ErosionConditions c = dem_conditions(4.0);
  const double m_inf = 0.09371387459;
  EXPECT_NEAR(final_mass_loss(p, c), m_inf, 1e-9 * m_inf);
  EXPECT_NEAR(volume_exchange_rate(p, c, 0.5 * m_inf, 0.35), 0.08122498275, 1e-9 * 0.08122498275);
  EXPECT_DOUBLE_EQ(volume_exchange_rate(p, c, final_mass_loss(p, c), 0.35), 0.0);  // nothing left to erode
}

TEST(ThesisErosion, ChecksNameTheParameterAndWhatIsAccepted) {
  EXPECT_FALSE(check(thesis_table_6_3_cfd_dem()).has_value());
  EXPECT_FALSE(check(thesis_table_6_4_laboratory()).has_value());
  ThesisErosionParams p = thesis_table_6_3_cfd_dem();
  p.onset_steepness_s_m = -830.0;
  const ParameterCheck problem = check(p);
  ASSERT_TRUE(problem.has_value());
  char message[160];
  format_problem(*problem, message, sizeof message);
  EXPECT_STREQ(message,
               "parameter erosion.onset_steepness_s_m = -830: accepted > 0 s/m (file key "
               "erosion.onset_steepness)");

  ErosionConditions c = dem_conditions(4.0);
  c.seepage_velocity_m_s = NAN;
  ASSERT_TRUE(check(c).has_value());
  EXPECT_STREQ(check(c)->parameter, "seepage_velocity_m_s");
  c = dem_conditions(4.0);
  c.mean_stress_Pa = 0.0;
  ASSERT_TRUE(check(c).has_value());
  EXPECT_STREQ(check(c)->parameter, "mean_stress_Pa");
}

TEST(ResidualFinesErosion, StopsAtTheResidualFinesContent) {
  const ResidualFinesErosionParams p{1.0e-3, 1.0, 0.5, 30.0 * kilopascal, 0.2};
  EXPECT_FALSE(check(p).has_value());
  ResidualFinesInputs in{1.0e-4, 60.0 * kilopascal, 0.4, 0.4};
  const double rate = volume_exchange_rate(p, in);
  EXPECT_NEAR(rate, 1.0e-3 * 1.0e-4 * std::sqrt(2.0) * 0.2 * 0.4, 1e-20);
  in.fines_content = 0.2;
  EXPECT_EQ(volume_exchange_rate(p, in), 0.0);
  in.fines_content = 0.3;  // linear in f_c: half-way, half the rate
  EXPECT_NEAR(volume_exchange_rate(p, in), 0.5 * rate, 1e-20);
  ResidualFinesErosionParams bad = p;
  bad.residual_fines_content = 1.0;
  ASSERT_TRUE(check(bad).has_value());
  EXPECT_STREQ(check(bad)->parameter, "residual_fines_erosion.residual_fines_content");
}

TEST(UzuokaErosion, Eq46InvertsEq45) {
  const UzuokaErosionParams p{25.0, 0.1};
  EXPECT_FALSE(check(p).has_value());
  const UzuokaInputs in{0.3, 0.3, 2.0e-3};
  const double n_hat = volume_exchange_rate(p, in);
  EXPECT_NEAR(n_hat, 25.0 * 0.7 * 0.2 * 2.0e-3, 1e-17);
  EXPECT_GT(n_hat, 0.0);  // positive for erosion (conventions.hpp), unlike the printed Eq 4.5
  EXPECT_NEAR(uzuoka_rate_coefficient(n_hat, 0.1, in), 25.0, 1e-12);
}

// Both permeability laws at phi = 0.45, f_c = 0.3 from phi_0 = 0.375, f_c0 = 0.4 with
// k_0 = 7.5e-5 m/s, by hand (values carried to 10 digits: relative tolerance 1e-9):
//   Eq 6.16, m_k = 0.9: ([1 - 0.3 * 0.55] / [1 - 0.4 * 0.625])^2.7 = (0.835 / 0.75)^2.7
//                       = 1.113333^2.7 = 1.336251, k = 1.002188e-4 m/s;
//   Eq 7.10, k_1 = 3, k_2 = 2: (0.45 / 0.375)^3 (0.625 / 0.55)^2 = 1.728 * 1.291322 = 2.231405,
//                       k = 1.673554e-4 m/s;
// at the initial state both give k_0. The printed Eq 6.16 at Table 6.4's state (e_0 = 0.53,
// phi_0 = 0.53 / 1.53 = 0.3464052, f_c0 = 0.35, m_k = 4): [1 - 0.35 * 0.6535948]^12
// = 0.7712418^12 = 0.04428809; the printed Eq 7.10 at phi = 0.45: 0.45^3 / 0.55^2 = 0.3012397.
TEST(Permeability, LawsAgainstHandComputedValues) {
  constexpr double relative = 1e-9;
  const PermeabilityParams fines{PermeabilityLaw::fines_content, 7.5e-5, 0.9, 0.0, 0.0};
  const PermeabilityParams porosity{PermeabilityLaw::porosity, 7.5e-5, 0.0, 3.0, 2.0};
  EXPECT_NEAR(permeability(fines, 0.45, 0.3, 0.375, 0.4), 1.002188318e-4, relative * 1.002188318e-4);
  EXPECT_NEAR(permeability(porosity, 0.45, 0.3, 0.375, 0.4), 1.673553719e-4, relative * 1.673553719e-4);
  EXPECT_NEAR(permeability(fines, 0.375, 0.4, 0.375, 0.4), 7.5e-5, relative * 7.5e-5);
  EXPECT_NEAR(permeability(porosity, 0.375, 0.4, 0.375, 0.4), 7.5e-5, relative * 7.5e-5);
  const PermeabilityParams table_6_4{PermeabilityLaw::fines_content, 7.5e-5, 4.0, 0.0, 0.0};
  EXPECT_NEAR(printed_law_factor(table_6_4, 0.53 / 1.53, 0.35), 0.04428808662, relative * 0.04428808662);
  EXPECT_NEAR(printed_law_factor(porosity, 0.45, 0.3), 0.3012396694, relative * 0.3012396694);
}

}  // namespace
}  // namespace suffusion
