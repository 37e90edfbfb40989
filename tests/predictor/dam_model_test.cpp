// The dam reduced-order model against analytical solutions: one cell at constant head and
// permeability against the closed form of its erosion, second-order convergence in the
// sub-step, the lagged head without erosion, the fines bookkeeping, the series resistance,
// the strains against the critical-state model, failure, forecasts and threshold times
// against stepping, and what retune re-derives.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <vector>

#include "dam_test_params.hpp"
#include "suffusion/predictor/dam_model.hpp"

namespace suffusion {
namespace {

constexpr double day_s = 86400.0;

// Sub-steps of max_step_s alone (no erosion control): the scheme's own order and exactness.
DamSettings daily(double max_step_s = day_s) { return {max_step_s, 0.0, 1e3, 1e300}; }

// Erodes three times faster than the thesis dam's cells: f_c near f_rhs within 120 days.
constexpr double fast_gradient_per_head = 0.12;

// One cell at constant permeability (Eq 7.10 with k_1 = k_2 = 0: k = k_0), so that its
// gradient, flux and the rate constant R0 of n_hat = R0 (f_c - f_rhs) are constant.
DamModelParams one_cell(double head_m) {
  DamModelParams p = dam_test::thesis_dam(1);
  p.cells[0].gradient_per_head = fast_gradient_per_head;
  p.soil.permeability.porosity_exponent = 0.0;
  p.soil.permeability.solid_fraction_exponent = 0.0;
  p.initial_head_m = head_m;
  return p;
}

// f_c(t) of d f_c/dt = -R0 (1 - f_c)^2 (f_c - f_rhs) / A: with u = 1 - f_c, r = 1 - f_rhs,
// G(u) = -1/(r u) + ln(u / (r - u)) / r^2 rises by R0 t / A. Solved for u by bisection.
double closed_form_fines(const DamModelParams& p, double t_s) {
  const DamSoilParams& soil = p.soil;
  const double k_0 = soil.permeability.initial_m_s;
  const double v = k_0 * p.cells[0].gradient_per_head * p.initial_head_m;
  const double r0 = p.erosion_scale * soil.erosion.rate_coefficient * std::pow(v, soil.erosion.velocity_exponent) *
                    std::pow(p.cells[0].mean_stress_Pa / soil.erosion.reference_stress_Pa,
                             soil.erosion.stress_exponent) *
                    soil.initial_fines_content;
  const double a = (1.0 - soil.initial_porosity) * (1.0 - soil.initial_fines_content);
  const double r = 1.0 - soil.erosion.residual_fines_content;
  const auto g = [r](double u) { return -1.0 / (r * u) + std::log(u / (r - u)) / (r * r); };
  const double target = g(1.0 - soil.initial_fines_content) + r0 * t_s / a;
  double low = 1.0 - soil.initial_fines_content, high = r;  // g rises in u
  for (int k = 0; k < 200; ++k) {
    const double mid = 0.5 * (low + high);
    (g(mid) < target ? low : high) = mid;
  }
  return 1.0 - 0.5 * (low + high);
}

// The model stepped at a constant head with a reading every `every_days`, its f_c at each.
std::vector<double> fines_at_constant_head(const DamModelParams& p, const DamSettings& s, int days, int every_days = 1) {
  DamModel model(p, s);
  std::vector<double> fines;
  DamOutput out{};
  for (int d = every_days; d <= days; d += every_days) {
    EXPECT_EQ(model.step({d * day_s, p.initial_head_m}, out), SUFFUSION_OK);
    fines.push_back(out.cell_fines_content[0]);
  }
  return fines;
}

TEST(DamModel, ParameterSetsOfTheTestsPass) {
  EXPECT_FALSE(check(dam_test::thesis_dam(16)));
  EXPECT_FALSE(check(one_cell(4.0)));
  EXPECT_FALSE(check(daily()));
}

// Daily steps (beta dt = 0.1 at the start) against the closed form over 120 days, in which
// f_c falls from 0.4 to within 1e-3 of f_rhs: within 3e-5 of f_c (measured 1.7e-5).
TEST(DamModel, OneCellAtConstantHeadMatchesTheClosedForm) {
  const DamModelParams p = one_cell(4.0);
  ASSERT_FALSE(check(p));
  const std::vector<double> fines = fines_at_constant_head(p, daily(), 120);
  double worst = 0.0;
  for (int d = 1; d <= 120; ++d) worst = std::max(worst, std::fabs(fines[d - 1] - closed_form_fines(p, d * day_s)));
  EXPECT_LT(worst, 3e-5);
  EXPECT_LT(fines.back() - p.soil.erosion.residual_fines_content, 1e-3);
  EXPECT_GT(fines.back(), p.soil.erosion.residual_fines_content);  // the exponential step never crosses f_rhs
}

// Halving the sub-step (1, 1/2, 1/4 day under daily readings) quarters the error at day 20
// (second order): ratios within 3.5-4.5 (measured 4.00, 4.00).
TEST(DamModel, SubStepsConvergeAtSecondOrder) {
  const DamModelParams p = one_cell(4.0);
  const double exact = closed_form_fines(p, 20 * day_s);
  double errors[3];
  for (int k = 0; k < 3; ++k) {
    errors[k] = std::fabs(fines_at_constant_head(p, daily(day_s / (1 << k)), 20).back() - exact);
  }
  EXPECT_NEAR(errors[0] / errors[1], 4.0, 0.5) << errors[0] << " " << errors[1];
  EXPECT_NEAR(errors[1] / errors[2], 4.0, 0.5) << errors[1] << " " << errors[2];
}

// Readings every 14 days with sub-steps of up to 14 days: the erosion control (the default
// max_erosion_per_step, 0.1 of the erodible fines a sub-step) shortens them while the cell erodes
// fast and keeps f_c within 3e-5 of the closed form over 126 days (measured 9.2e-6); 14-day
// sub-steps alone miss it by more than 3e-4 (measured 1.1e-3).
TEST(DamModel, ErosionControlKeepsLongStepsAccurate) {
  const DamModelParams p = one_cell(4.0);
  auto worst_error = [&](const DamSettings& s) {
    const std::vector<double> fines = fines_at_constant_head(p, s, 126, 14);
    double worst = 0.0;
    for (std::size_t k = 0; k < fines.size(); ++k) {
      worst = std::max(worst, std::fabs(fines[k] - closed_form_fines(p, 14.0 * static_cast<double>(k + 1) * day_s)));
    }
    return worst;
  };
  DamSettings controlled;
  controlled.max_step_s = 14.0 * day_s;
  EXPECT_EQ(controlled.max_erosion_per_step, 0.1);
  const double with_control = worst_error(controlled);
  const double without = worst_error(daily(14.0 * day_s));
  EXPECT_LT(with_control, 3e-5);
  EXPECT_GT(without, 3e-4);
}

// lambda_e = 0: nothing erodes, so the settlement is c_j h_lag with h_lag = h (1 - exp(-t/tau))
// for a head held from the undrained start (to 1e-12 relative), the strains are zero and the
// piezometer heads b_j h.
TEST(DamModel, WithoutErosionTheSettlementIsTheLaggedHead) {
  DamModelParams p = dam_test::thesis_dam(4);
  p.soil.erosion.rate_coefficient = 0.0;
  ASSERT_FALSE(check(p));
  DamModel model(p, daily());
  const double h = p.initial_head_m, tau = p.head_lag_s;
  DamOutput out = model.output();
  EXPECT_EQ(out.settlement_m[0], 0.0);
  for (int d = 1; d <= 40; ++d) {
    ASSERT_EQ(model.step({d * day_s, h}, out), SUFFUSION_OK);
    const double lagged = h * (1.0 - std::exp(-d * day_s / tau));
    for (int j = 0; j < 2; ++j) {
      EXPECT_NEAR(out.settlement_m[j], p.points[j].settlement_per_head * lagged, 1e-12 * lagged) << d;
      EXPECT_NEAR(out.horizontal_displacement_m[j], p.points[j].displacement_per_head * lagged, 1e-12 * lagged);
      EXPECT_EQ(out.piezometer_head_m[j], p.points[j].piezometer_per_head * h);
    }
    EXPECT_EQ(out.cell_volumetric_strain[0], 0.0);
    EXPECT_EQ(out.eroded_fraction, 0.0);
  }
}

// The eroded fraction is the area-weighted loss of the cells' fines volume (1 - phi) f_c, every
// cell keeps its stable solid (Eq 7.8), and the points report their cells' f_c (to 1e-14).
TEST(DamModel, FinesBookkeeping) {
  const DamModelParams p = dam_test::thesis_dam(4);
  DamModel model(p, daily());
  const double a = (1.0 - p.soil.initial_porosity) * (1.0 - p.soil.initial_fines_content);
  DamOutput out{};
  for (int d = 1; d <= 200; ++d) ASSERT_EQ(model.step({d * day_s, 4.0 + std::sin(0.1 * d)}, out), SUFFUSION_OK);
  double detached = 0.0;
  for (int i = 0; i < p.cell_count; ++i) {
    const double phi = out.cell_porosity[i], f_c = out.cell_fines_content[i];
    detached += p.cells[i].area_m2 * ((1.0 - p.soil.initial_porosity) * p.soil.initial_fines_content - (1.0 - phi) * f_c);
    EXPECT_NEAR((1.0 - phi) * (1.0 - f_c), a, 1e-14);
  }
  EXPECT_NEAR(out.eroded_fraction, detached / p.total_fines_m2, 1e-14);
  EXPECT_GT(out.eroded_fraction, 0.05);
  EXPECT_EQ(out.fines_content[0], out.cell_fines_content[0]);
  EXPECT_EQ(out.fines_content[1], out.cell_fines_content[3]);
  EXPECT_LT(out.cell_fines_content[0], out.cell_fines_content[3]);  // erosion from the seepage point outward
}

// Where erosion raised k the gradient falls (i_i = a_i h (k_0/k_i)/R) and elsewhere it rises (R
// fell): recomputed from the outputs with permeability() to 1e-12; Q = S k_0 h / R rises.
TEST(DamModel, GradientsFollowTheSeriesResistance) {
  DamModelParams p = dam_test::thesis_dam(2);
  p.cells[0].gradient_per_head = fast_gradient_per_head;
  p.cells[1].gradient_per_head = 0.005;  // barely erodes
  DamModel model(p, daily());
  const DamOutput start = model.output();
  DamOutput out{};
  for (int d = 1; d <= 100; ++d) ASSERT_EQ(model.step({d * day_s, 4.0}, out), SUFFUSION_OK);
  const DamSoilParams& soil = p.soil;
  const double k_0 = soil.permeability.initial_m_s;
  double k[2], r = 1.0;
  for (int i = 0; i < 2; ++i) {
    k[i] = permeability(soil.permeability, out.cell_porosity[i], out.cell_fines_content[i], soil.initial_porosity,
                        soil.initial_fines_content);
    r += p.cells[i].resistance_share * (k_0 / k[i] - 1.0);
  }
  EXPECT_GT(k[0], 2.0 * k_0);
  EXPECT_LT(out.cell_gradient[0], start.cell_gradient[0]);
  EXPECT_GT(out.cell_gradient[1], start.cell_gradient[1]);
  for (int i = 0; i < 2; ++i) {
    EXPECT_NEAR(out.cell_gradient[i], p.cells[i].gradient_per_head * 4.0 * (k_0 / k[i]) / r, 1e-12);
  }
  EXPECT_NEAR(out.discharge_m2_s, p.discharge_shape_factor * k_0 * 4.0 / r, 1e-15);
  EXPECT_GT(out.discharge_m2_s, start.discharge_m2_s);
}

// Eq 6.41 telescopes: the accumulated shear strain is the increment from the initial state to
// the final one (1e-12); the volumetric strain compacts as the soil softens.
TEST(DamModel, ErosionStrainsFollowTheCriticalStateModel) {
  const DamModelParams p = dam_test::thesis_dam(4);
  DamModel model(p, daily());
  DamOutput out{};
  for (int d = 1; d <= 150; ++d) ASSERT_EQ(model.step({d * day_s, 4.0}, out), SUFFUSION_OK);
  const double e_0 = p.soil.initial_porosity / (1.0 - p.soil.initial_porosity);
  for (int i = 0; i < p.cell_count; ++i) {
    const double p_Pa = p.cells[i].mean_stress_Pa, q_Pa = p.cells[i].deviatoric_stress_Pa;
    const double phi = out.cell_porosity[i];
    const StrainIncrement whole = constant_stress_strain_increment(
        p.soil.critical_state, {e_0, p.soil.initial_fines_content, p_Pa, q_Pa},
        {phi / (1.0 - phi), out.cell_fines_content[i], p_Pa, q_Pa});
    EXPECT_NEAR(out.cell_shear_strain[i], whole.shear, 1e-12) << i;
    EXPECT_GT(out.cell_shear_strain[i], 0.0);
    EXPECT_GT(out.cell_volumetric_strain[i], 0.0);
  }
  EXPECT_EQ(out.flags, 0u);
  EXPECT_GT(out.settlement_m[0], p.points[0].settlement_per_head * 4.0);  // erosion adds to the head's share
}

// A cell started just below its peak strength fails as erosion lowers M_p: flagged, its strains
// frozen from then on, its fines still eroding.
TEST(DamModel, ACellAtItsPeakStrengthFailsAndStopsStraining) {
  DamModelParams p = dam_test::thesis_dam(1);
  p.cells[0].gradient_per_head = fast_gradient_per_head;
  const double e_0 = p.soil.initial_porosity / (1.0 - p.soil.initial_porosity);
  const double peak = strength_ratios(at_stress(p.soil.critical_state, p.cells[0].mean_stress_Pa, 0.0), e_0,
                                      p.soil.initial_fines_content)
                          .peak;
  p.cells[0].deviatoric_stress_Pa = 0.97 * peak * p.cells[0].mean_stress_Pa;
  ASSERT_FALSE(check(p));
  DamModel model(p, daily());
  DamOutput out{}, at_failure{};
  int failed_on = 0;
  for (int d = 1; d <= 100; ++d) {
    ASSERT_EQ(model.step({d * day_s, 4.0}, out), SUFFUSION_OK);
    if (failed_on == 0 && (out.flags & SUFFUSION_FLAG_FAILED)) {
      failed_on = d;
      at_failure = out;
    }
  }
  ASSERT_GT(failed_on, 0);
  EXPECT_TRUE(out.flags & SUFFUSION_FLAG_FAILED);
  EXPECT_EQ(out.cell_shear_strain[0], at_failure.cell_shear_strain[0]);
  EXPECT_EQ(out.cell_volumetric_strain[0], at_failure.cell_volumetric_strain[0]);
  EXPECT_LT(out.cell_fines_content[0], at_failure.cell_fines_content[0]);
  EXPECT_TRUE(std::isfinite(out.settlement_m[0]));
}

// A forecast through daily readings equals stepping them, bit for bit, and leaves the model as
// it was.
TEST(DamModel, ForecastEqualsSteppingThePath) {
  const DamModelParams p = dam_test::thesis_dam(4);
  DamModel model(p, daily());
  DamOutput out{};
  ASSERT_EQ(model.step({10 * day_s, 4.2}, out), SUFFUSION_OK);
  std::vector<DamReading> path;
  for (int d = 11; d <= 70; ++d) path.push_back({d * day_s, 4.0 + 0.5 * std::sin(0.2 * d)});
  std::vector<DamOutput> rows(61);
  std::size_t written = 0;
  ASSERT_EQ(model.forecast(path.data(), path.size(), 60 * day_s, day_s, rows.data(), rows.size(), &written),
            SUFFUSION_OK);
  ASSERT_EQ(written, 61u);
  const DamOutput now = model.output();
  EXPECT_EQ(std::memcmp(&now, &rows[0], sizeof now), 0);
  DamModel stepper = model;
  for (std::size_t k = 0; k < path.size(); ++k) {
    ASSERT_EQ(stepper.step(path[k], out), SUFFUSION_OK);
    ASSERT_EQ(std::memcmp(&out, &rows[k + 1], sizeof out), 0) << k;
  }
  const DamOutput after = model.output();
  EXPECT_EQ(std::memcmp(&now, &after, sizeof now), 0);
}

// The time to a threshold is the crossing of a daily forecast, linear between its rows (1e-6
// relative), for each quantity; INFINITY when not reached, the current time when reached.
TEST(DamModel, TimeToThresholdAgreesWithTheForecastsCrossing) {
  const DamModelParams p = dam_test::thesis_dam(4);
  DamModel model(p, daily());
  DamOutput out{};
  ASSERT_EQ(model.step({5 * day_s, 4.0}, out), SUFFUSION_OK);
  const double horizon_s = 300 * day_s;
  const DamReading path[] = {{5 * day_s + horizon_s, 4.0}};
  std::vector<DamOutput> rows(301);
  std::size_t written = 0;
  ASSERT_EQ(model.forecast(path, 1, horizon_s, day_s, rows.data(), rows.size(), &written), SUFFUSION_OK);
  using Q = DamModel::Quantity;
  struct Case {
    Q quantity;
    int point;
    double (*value)(const DamOutput&);
    double sign;
  };
  const Case cases[] = {
      {Q::settlement, 0, [](const DamOutput& o) { return o.settlement_m[0]; }, 1.0},
      {Q::fines_content, 1, [](const DamOutput& o) { return o.fines_content[1]; }, -1.0},
      {Q::eroded_fraction, 0, [](const DamOutput& o) { return o.eroded_fraction; }, 1.0},
  };
  for (const Case& c : cases) {
    const double first = c.value(rows[0]), last = c.value(rows[300]);
    const double threshold = first + 0.6 * (last - first);
    double crossing = INFINITY;
    for (std::size_t k = 1; k < rows.size() && std::isinf(crossing); ++k) {
      const double a = c.sign * c.value(rows[k - 1]), b = c.sign * c.value(rows[k]);
      if (b >= c.sign * threshold) {
        crossing = rows[k - 1].time_s + day_s * (c.sign * threshold - a) / (b - a);
      }
    }
    double t = 0.0;
    ASSERT_EQ(model.time_to_threshold(path, 1, horizon_s, c.quantity, c.point, threshold, &t), SUFFUSION_OK);
    EXPECT_NEAR(t, crossing, 1e-6 * crossing) << static_cast<int>(c.quantity);
    ASSERT_EQ(model.time_to_threshold(path, 1, horizon_s, c.quantity, c.point, last + c.sign, &t), SUFFUSION_OK);
    EXPECT_TRUE(std::isinf(t));
    ASSERT_EQ(model.time_to_threshold(path, 1, horizon_s, c.quantity, c.point, first, &t), SUFFUSION_OK);
    EXPECT_EQ(t, 5 * day_s);
  }
  double t = 0.0;
  EXPECT_EQ(model.time_to_threshold(path, 1, horizon_s, Q::settlement, 2, 0.1, &t), SUFFUSION_ERROR_INVALID_PARAMETER);
}

// Without suffusion strains the critical state is not needed (nor checked) and the settlement
// comes from the head alone.
TEST(DamModel, WithoutSuffusionStrainsOnlyTheHeadSettles) {
  DamModelParams p = dam_test::thesis_dam(4);
  p.soil.suffusion_strains = false;
  p.soil.critical_state = {};
  p.head_lag_s = 0.0;
  ASSERT_FALSE(check(p));
  DamModel model(p, daily());
  DamOutput out{};
  ASSERT_EQ(model.step({100 * day_s, 4.0}, out), SUFFUSION_OK);
  EXPECT_GT(out.eroded_fraction, 0.05);
  EXPECT_EQ(out.cell_shear_strain[0], 0.0);
  EXPECT_EQ(out.settlement_m[0], p.points[0].settlement_per_head * 4.0);
}

// retune keeps the cells' factors at their stresses while the erosion law, the critical state
// and the stresses are unchanged (the filter's multipliers): a retune to the same parameters
// changes no bit of the next month; a cell's q, the critical state or the erosion rate changed
// re-derives them (that cell's strains, every cell's strains, every cell's f_c differ).
TEST(DamModel, RetuneRederivesTheStressFactorsOnlyWhereTheirInputsChange) {
  const DamModelParams p = dam_test::thesis_dam(4);
  DamModelParams q_raised = p, critical_state = p, erosion = p;
  q_raised.cells[0].deviatoric_stress_Pa *= 1.1;
  critical_state.soil.critical_state.critical_friction_angle *= 1.02;
  erosion.soil.erosion.rate_coefficient *= 2.0;
  for (const DamModelParams* changed : {&q_raised, &critical_state, &erosion}) ASSERT_FALSE(check(*changed));
  const auto month_after_retune = [&](const DamModelParams* retuned) {
    DamModel model(p, daily());
    DamOutput out{};
    for (int d = 1; d <= 30; ++d) EXPECT_EQ(model.step({d * day_s, 4.0}, out), SUFFUSION_OK);
    if (retuned != nullptr) model.retune(*retuned);
    for (int d = 31; d <= 60; ++d) EXPECT_EQ(model.step({d * day_s, 4.0}, out), SUFFUSION_OK);
    return out;
  };
  const DamOutput kept = month_after_retune(nullptr), same = month_after_retune(&p);
  using Cells = std::array<double, dam_max_cells>;
  const auto same_cells = [](const Cells& a, const Cells& b, int from, int to) {  // bit for bit
    return std::memcmp(&a[from], &b[from], static_cast<std::size_t>(to - from) * sizeof(double)) == 0;
  };
  EXPECT_TRUE(same_cells(same.cell_fines_content, kept.cell_fines_content, 0, 4));
  EXPECT_TRUE(same_cells(same.cell_shear_strain, kept.cell_shear_strain, 0, 4));
  EXPECT_EQ(std::memcmp(same.settlement_m.data(), kept.settlement_m.data(), sizeof(kept.settlement_m)), 0);

  const DamOutput q = month_after_retune(&q_raised);
  EXPECT_NE(q.cell_shear_strain[0], kept.cell_shear_strain[0]) << "cell 0's q was raised";
  EXPECT_TRUE(same_cells(q.cell_shear_strain, kept.cell_shear_strain, 1, 4));
  const DamOutput cs = month_after_retune(&critical_state);
  for (int i = 0; i < 4; ++i) EXPECT_NE(cs.cell_shear_strain[i], kept.cell_shear_strain[i]) << "cell " << i;
  const DamOutput e = month_after_retune(&erosion);
  for (int i = 0; i < 4; ++i) EXPECT_LT(e.cell_fines_content[i], kept.cell_fines_content[i]) << "cell " << i;
}

}  // namespace
}  // namespace suffusion
