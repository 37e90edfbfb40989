// The dam fit recovers a dam model from runs that the model itself made: the runs of a known
// model (3 cells, 4 watched points, lags on the fit's grids) stand in for fem_ref's, with the
// cells as the candidates; the fitted model predicts a head history it never saw (seasonal) to
// within 1e-4 of the largest settlement, and its factors match the known ones.
#include <gtest/gtest.h>

#include <cmath>

#include "suffusion/common/config.hpp"
#include "suffusion/predictor/conventions.hpp"
#include "suffusion/training/dam_fit.hpp"

namespace suffusion::training {
namespace {

FemScene scene(const std::string& name) {
  return make_fem_scene(config::parse_scene("kind = \"fem\"\nname = \"" + name + "\"\n", name + ".toml", {&config::fem_schema()}));
}

DamModelParams known(const FemScene& s) {
  DamModelParams m;
  m.soil = dam_soil(s);
  m.cell_count = 3;
  const double a[] = {0.2, 0.08, 0.03}, rho[] = {0.3, 0.2, 0.1}, p[] = {40e3, 60e3, 80e3}, q[] = {10e3, 15e3, 20e3},
               area[] = {5.0, 10.0, 20.0};
  for (int i = 0; i < 3; ++i) m.cells[i] = {a[i], rho[i], p[i], q[i], area[i]};
  m.point_count = 4;
  for (int j = 0; j < 4; ++j) {
    DamPointParams& point = m.points[j];
    point.settlement_per_head = 1e-4 * (j + 1);
    point.displacement_per_head = -2e-5 * (j + 1);
    point.piezometer_per_head = -0.2 * (j + 1);
    for (int i = 0; i < 3; ++i) {
      point.settlement_per_volumetric_strain[i] = 0.5 * (i + 1) + j;
      point.settlement_per_shear_strain[i] = 0.1 * (3 - i);
      point.displacement_per_volumetric_strain[i] = 0.2 * (j - 1.5);
      point.displacement_per_shear_strain[i] = -0.05 * i;
    }
    point.fines_cell = j % 3;
  }
  m.erosion_scale = 1.0;
  m.discharge_shape_factor = 0.8;
  m.total_fines_m2 = dam_section_fines_m2(s);
  m.head_lag_s = 1.0 * units::day;
  m.strain_lag_s = 3.0 * units::day;
  return m;
}

// A run as fem_ref writes it, made by the known model under `heads` (daily).
DamRun run_of(const std::string& name, const std::vector<double>& heads, bool erosion) {
  DamRun run;
  run.name = name;
  run.shape = name.substr(name.find_last_of('-') + 1);
  run.scene = scene(name);
  if (!erosion) run.scene.rate_coefficient = 0.0;
  DamModelParams m = known(run.scene);
  m.initial_head_m = heads.front();
  DamSettings settings;
  settings.max_step_s = units::day;
  DamModel dam(m, settings);
  std::vector<DamOutput> out{dam.output()};
  for (std::size_t k = 1; k < heads.size(); ++k) {
    DamOutput o;
    EXPECT_EQ(dam.step({static_cast<double>(k) * units::day, heads[k]}, o), SUFFUSION_OK);
    out.push_back(o);
  }
  for (std::size_t k = 0; k < heads.size(); ++k) {
    const DamOutput& o = out[k];
    run.t_s.push_back(static_cast<double>(k) * units::day);
    run.series["head_drop"].push_back(o.head_m);
    run.series["discharge"].push_back(o.discharge_m2_s);
    run.series["eroded_fraction"].push_back(o.eroded_fraction);
    for (int i = 0; i < 3; ++i) {
      const std::string c = "c0" + std::to_string(i);
      run.series["gradient_" + c].push_back(o.cell_gradient[i]);
      run.series["fines_content_" + c].push_back(o.cell_fines_content[i]);
      run.series["mean_stress_" + c].push_back(m.cells[i].mean_stress_Pa);
      run.series["deviatoric_stress_" + c].push_back(m.cells[i].deviatoric_stress_Pa);
    }
    for (int j = 0; j < 4; ++j) {
      const std::string& p = dam_monitored_points[static_cast<std::size_t>(j)];
      run.series["settlement_" + p].push_back(o.settlement_m[j]);
      run.series["horizontal_displacement_" + p].push_back(o.horizontal_displacement_m[j]);
      run.series["piezometer_head_" + p].push_back(o.piezometer_head_m[j]);
      run.series["fines_content_" + p].push_back(o.fines_content[j]);
    }
  }
  return run;
}

std::vector<double> heads(const std::string& shape, double level) {
  std::vector<double> h;
  for (int day = 0; day <= 200; ++day) {
    if (shape == "steady") h.push_back(level);
    if (shape == "rising") h.push_back(level * (0.25 + 0.75 * std::min(day / 120.0, 1.0)));
    if (shape == "seasonal") h.push_back(level * (0.7 + 0.3 * std::sin(2.0 * M_PI * day / 365.0)));
  }
  return h;
}

DamRunPair pair(const std::string& name, const std::string& shape, double level) {
  return {run_of(name, heads(shape, level), true), run_of(name + "-off", heads(shape, level), false)};
}

TEST(DamFit, RecoversAModelFromItsOwnRuns) {
  const std::vector<DamRunPair> training{pair("run00-steady", "steady", 2.0), pair("run01-steady", "steady", 4.0),
                                         pair("run02-rising", "rising", 3.0), pair("run03-rising", "rising", 5.0)};
  const DamFit fit = fit_dam(training, 3);
  ASSERT_EQ(fit.cell_names, (std::vector<std::string>{"c00", "c01", "c02"}));
  const DamModelParams truth = known(training.front().eroding.scene);
  for (int i = 0; i < 3; ++i) {
    EXPECT_NEAR(fit.model.cells[i].gradient_per_head, truth.cells[i].gradient_per_head, 1e-12) << i;
    EXPECT_NEAR(fit.model.cells[i].resistance_share, truth.cells[i].resistance_share, 1e-4) << i;
    EXPECT_NEAR(fit.model.cells[i].area_m2, truth.cells[i].area_m2, 1e-3 * truth.cells[i].area_m2) << i;
  }
  EXPECT_NEAR(fit.model.erosion_scale, 1.0, 1e-3);
  EXPECT_NEAR(fit.model.discharge_shape_factor, truth.discharge_shape_factor, 1e-9);
  EXPECT_EQ(fit.model.head_lag_s, truth.head_lag_s);
  EXPECT_EQ(fit.model.strain_lag_s, truth.strain_lag_s);

  const DamRunPair unseen = pair("run04-seasonal", "seasonal", 4.0);
  const DamPrediction prediction = predict_dam_run(fit, unseen.eroding);
  for (std::size_t j = 0; j < dam_monitored_points.size(); ++j) {
    const std::vector<double>& reference = unseen.eroding.at("settlement_" + dam_monitored_points[j]);
    const double largest = std::abs(*std::max_element(reference.begin(), reference.end(),
                                                      [](double x, double y) { return std::abs(x) < std::abs(y); }));
    for (std::size_t k = 0; k < reference.size(); ++k) {
      EXPECT_NEAR(prediction.outputs[k].settlement_m[j], reference[k], 1e-4 * largest) << dam_monitored_points[j] << " day " << k;
    }
  }
}

}  // namespace
}  // namespace suffusion::training
