// Analytic derivatives of the erosion laws against central finite differences, at random
// states inside the laws' domains: relative error <= 1e-6 for each derivative (the step is
// 1e-6 of the variable's scale; the truncation error of central differences is far smaller).
#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <random>
#include <string>

#include "suffusion/predictor/conventions.hpp"
#include "suffusion/predictor/erosion_residual_fines.hpp"
#include "suffusion/predictor/erosion_thesis.hpp"
#include "suffusion/predictor/erosion_uzuoka.hpp"
#include "suffusion/predictor/permeability.hpp"

namespace suffusion {
namespace {

constexpr int samples = 50;
constexpr double tolerance = 1e-6;

// d f / d x at x by central differences, with step relative to the variable's scale (|x|
// unless given).
double central_difference(const std::function<double(double)>& f, double x, double scale = 0.0) {
  const double h = 1e-6 * std::max(scale > 0.0 ? scale : std::fabs(x), 1e-12);
  return (f(x + h) - f(x - h)) / (2.0 * h);
}

// Asserts |analytic - numeric| <= tolerance * max(|analytic|, |numeric|, floor).
void expect_derivative(double analytic, double numeric, double floor, const std::string& what) {
  const double scale = std::max({std::fabs(analytic), std::fabs(numeric), floor});
  EXPECT_LE(std::fabs(analytic - numeric), tolerance * scale)
      << what << ": analytic " << analytic << ", finite difference " << numeric;
}

TEST(ErosionDerivatives, ThesisLawStateAndParameters) {
  std::mt19937 random(61);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  struct Case {
    ThesisErosionParams params;
    double velocity_span;  // v_f / v_fc drawn in [0.02, 0.02 + span]
    double ratio_span;     // eta drawn in [0.05, 0.05 + span]
  };
  // Table 6.4 (m_0 = 3.84) reaches the cap m_inf = 1 near v_fc: draw below it.
  for (const Case& set : {Case{thesis_table_6_3_cfd_dem(), 2.0, 1.2},
                          Case{thesis_table_6_4_laboratory(), 0.3, 0.8}}) {
    const ThesisErosionParams& base = set.params;
    int tested = 0;
    for (int s = 0; s < samples; ++s) {
      ThesisErosionParams p = base;
      p.stress_ratio_exponent = 1.0 + 7.0 * u(random);  // cover c_e from Table 6.3 to 6.4
      const ErosionConditions c{
          p.critical_velocity_m_s * (0.02 + set.velocity_span * u(random)),
          (20.0 + 200.0 * u(random)) * 1e3, 0.05 + set.ratio_span * u(random), 1.3 + 0.6 * u(random)};
      if (final_mass_loss(p, c) >= 0.99) continue;  // near the cap m_inf = 1 the law has a kink
      ++tested;
      const double m = 0.5 * final_mass_loss(p, c) * u(random);
      const ThesisErosionRateDerivatives d = mass_loss_rate_derivatives(p, c, m);
      const double floor = 1e-3 * std::fabs(rate_constant(p, c) * final_mass_loss(p, c));
      const double floor_scale = floor == 0.0 ? 1e-300 : floor;

      // At m itself, with the step scaled by m_inf (m may lie near 0).
      expect_derivative(d.mass_loss,
                        central_difference([&](double x) { return mass_loss_rate(p, c, x); }, m, final_mass_loss(p, c)),
                        floor_scale, "d/dm_e");
      auto wrt_condition = [&](double ErosionConditions::*field, double analytic, const char* name) {
        const double numeric = central_difference(
            [&](double x) {
              ErosionConditions cc = c;
              cc.*field = x;
              return mass_loss_rate(p, cc, m);
            },
            c.*field);
        expect_derivative(analytic, numeric, floor_scale / std::fabs(c.*field), name);
      };
      wrt_condition(&ErosionConditions::seepage_velocity_m_s, d.seepage_velocity, "d/dv_f");
      wrt_condition(&ErosionConditions::mean_stress_Pa, d.mean_stress, "d/dp'");
      wrt_condition(&ErosionConditions::stress_ratio, d.stress_ratio, "d/deta");
      wrt_condition(&ErosionConditions::peak_stress_ratio, d.peak_stress_ratio, "d/dM_p");

      auto wrt_parameter = [&](double ThesisErosionParams::*field, const char* name) {
        const double numeric = central_difference(
            [&](double x) {
              ThesisErosionParams pp = p;
              pp.*field = x;
              return mass_loss_rate(pp, c, m);
            },
            p.*field);
        expect_derivative(d.parameters.*field, numeric, floor_scale / std::fabs(p.*field), name);
      };
      wrt_parameter(&ThesisErosionParams::rate_coefficient, "d/dlambda_e");
      wrt_parameter(&ThesisErosionParams::velocity_exponent, "d/da_e");
      wrt_parameter(&ThesisErosionParams::stress_exponent, "d/db_e");
      wrt_parameter(&ThesisErosionParams::reference_stress_Pa, "d/dp_ref");
      wrt_parameter(&ThesisErosionParams::max_final_loss, "d/dm_0");
      wrt_parameter(&ThesisErosionParams::stress_coefficient, "d/dL_1");
      wrt_parameter(&ThesisErosionParams::stress_ratio_coefficient, "d/dL_2");
      wrt_parameter(&ThesisErosionParams::stress_ratio_exponent, "d/dc_e");
      wrt_parameter(&ThesisErosionParams::onset_steepness_s_m, "d/ds");
      wrt_parameter(&ThesisErosionParams::critical_velocity_m_s, "d/dv_fc");
    }
    EXPECT_GE(tested, samples / 2) << "too few states below the cap were drawn";
  }
}

TEST(ErosionDerivatives, ResidualFinesLaw) {
  std::mt19937 random(742);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  const ResidualFinesErosionParams p{1.1e-3, 2.0, 0.5, 30.0e3, 0.2};
  for (int s = 0; s < samples; ++s) {
    const ResidualFinesInputs in{1e-5 + 1e-4 * u(random), (10.0 + 100.0 * u(random)) * 1e3,
                                 0.25 + 0.15 * u(random), 0.4};
    const ResidualFinesRateDerivatives d = volume_exchange_rate_derivatives(p, in);
    const double floor = 1e-3 * std::fabs(volume_exchange_rate(p, in));
    auto wrt_input = [&](double ResidualFinesInputs::*field, double analytic, const char* name) {
      const double numeric = central_difference(
          [&](double x) {
            ResidualFinesInputs ii = in;
            ii.*field = x;
            return volume_exchange_rate(p, ii);
          },
          in.*field);
      expect_derivative(analytic, numeric, floor / std::fabs(in.*field), name);
    };
    wrt_input(&ResidualFinesInputs::seepage_velocity_m_s, d.seepage_velocity, "d/dv_f");
    wrt_input(&ResidualFinesInputs::mean_stress_Pa, d.mean_stress, "d/dp'");
    wrt_input(&ResidualFinesInputs::fines_content, d.fines_content, "d/df_c");
    auto wrt_parameter = [&](double ResidualFinesErosionParams::*field, const char* name) {
      const double numeric = central_difference(
          [&](double x) {
            ResidualFinesErosionParams pp = p;
            pp.*field = x;
            return volume_exchange_rate(pp, in);
          },
          p.*field);
      expect_derivative(d.parameters.*field, numeric, floor / std::fabs(p.*field), name);
    };
    wrt_parameter(&ResidualFinesErosionParams::rate_coefficient, "d/dlambda_e");
    wrt_parameter(&ResidualFinesErosionParams::velocity_exponent, "d/da_e");
    wrt_parameter(&ResidualFinesErosionParams::stress_exponent, "d/db_e");
    wrt_parameter(&ResidualFinesErosionParams::reference_stress_Pa, "d/dp_ref");
    wrt_parameter(&ResidualFinesErosionParams::residual_fines_content, "d/df_rhs");
  }
}

TEST(ErosionDerivatives, PermeabilityLaws) {
  std::mt19937 random(91);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  const PermeabilityParams laws[] = {{PermeabilityLaw::fines_content, 7.5e-5, 0.9, 0.0, 0.0},
                                     {PermeabilityLaw::porosity, 7.5e-5, 0.0, 3.0, 2.0}};
  for (const PermeabilityParams& p : laws) {
    for (int s = 0; s < samples; ++s) {
      const double phi = 0.2 + 0.3 * u(random), f_c = 0.1 + 0.3 * u(random);
      const PermeabilitySlopes d = permeability_slopes(p, phi, f_c, 0.375, 0.4);
      EXPECT_DOUBLE_EQ(d.permeability_m_s, permeability(p, phi, f_c, 0.375, 0.4));
      const double floor = 1e-3 * d.permeability_m_s;
      expect_derivative(d.by_porosity,
                        central_difference([&](double x) { return permeability(p, x, f_c, 0.375, 0.4); }, phi),
                        floor, "dk/dphi");
      expect_derivative(d.by_fines_content,
                        central_difference([&](double x) { return permeability(p, phi, x, 0.375, 0.4); }, f_c),
                        floor, "dk/df_c");
    }
  }
}

TEST(ErosionDerivatives, UzuokaLaw) {
  std::mt19937 random(45);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  const UzuokaErosionParams p{25.0, 0.1};
  for (int s = 0; s < samples; ++s) {
    const UzuokaInputs in{0.2 + 0.3 * u(random), 0.15 + 0.25 * u(random), 1e-4 + 1e-2 * u(random)};
    const UzuokaRateDerivatives d = volume_exchange_rate_derivatives(p, in);
    const double floor = 1e-3 * std::fabs(volume_exchange_rate(p, in));
    auto wrt_input = [&](double UzuokaInputs::*field, double analytic, const char* name) {
      const double numeric = central_difference(
          [&](double x) {
            UzuokaInputs ii = in;
            ii.*field = x;
            return volume_exchange_rate(p, ii);
          },
          in.*field);
      expect_derivative(analytic, numeric, floor / std::fabs(in.*field), name);
    };
    wrt_input(&UzuokaInputs::porosity, d.porosity, "d/dphi");
    wrt_input(&UzuokaInputs::fines_content, d.fines_content, "d/df_c");
    wrt_input(&UzuokaInputs::flux_m_s, d.flux, "d/dq_w");
    const double numeric_lambda = central_difference(
        [&](double x) { return volume_exchange_rate(UzuokaErosionParams{x, p.final_fines_content}, in); },
        p.rate_coefficient_per_m);
    expect_derivative(d.parameters.rate_coefficient_per_m, numeric_lambda, floor / 25.0, "d/dlambda_e");
    const double numeric_final = central_difference(
        [&](double x) { return volume_exchange_rate(UzuokaErosionParams{p.rate_coefficient_per_m, x}, in); },
        p.final_fines_content);
    expect_derivative(d.parameters.final_fines_content, numeric_final, floor / 0.1, "d/df_c_inf");
  }
}

}  // namespace
}  // namespace suffusion
