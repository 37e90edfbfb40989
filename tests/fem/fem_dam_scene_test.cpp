// The dam scene of fem_ref: its critical-state set comes from the scene ([critical_state],
// thesis Table 7.1 by default, bit for bit), its checkpoint restores every field it saved,
// and a seepage point narrower than the elements is an error that names its values.
#include <gtest/gtest.h>

#include <string>

#include "suffusion/fem/fem_scene.hpp"
#include "suffusion/fem/dam_checkpoint.hpp"
#include "suffusion/fem/dam_scene.hpp"
#include "suffusion/predictor/parameter_tables.hpp"

namespace suffusion::fem {
namespace {

FemScene scene(const std::string& extra = "") {
  return make_fem_scene(config::parse_scene("kind = \"fem\"\nname = \"dam\"\n" + extra, "dam.toml", {&config::fem_schema()}));
}

TEST(FemDamScene, CriticalStateSetIsTheScenes) {
  const CriticalStateParams table_7_1 = thesis_table_7_1_critical_state();
  const FemScene by_default = scene();
  for (const CriticalStateParameterEntry& p : critical_state_parameters) {
    EXPECT_EQ(by_default.critical_state.*p.member, table_7_1.*p.member) << p.key;
  }
  const FemScene steeper = scene("[critical_state]\nlambda = 0.1\n");
  EXPECT_EQ(steeper.critical_state.csl_slope, 0.1);
  EXPECT_EQ(steeper.critical_state.csl_exponent, table_7_1.csl_exponent);
}

TEST(FemDamCheckpoint, RestoresEverySavedField) {
  DamRunState state;
  state.unknowns = Eigen::VectorXd::LinSpaced(5, 0.0, 1.0);
  state.reference = Eigen::VectorXd::Constant(5, -2.0);
  state.discharged_m2 = 1.5e-3;
  state.dt_s = 3600.0;
  state.point_history = {1.0, 2.0, 3.0};
  state.failed_points = 4;
  const Checkpoint c = dam_checkpoint(state, 7, 86400.0);
  EXPECT_EQ(c.step, 7);
  EXPECT_EQ(c.time_s, 86400.0);
  EXPECT_EQ(c.reals.size(), 5u);
  EXPECT_EQ(c.integers.size(), 1u);
  const DamRunState back = dam_run_state(c);
  EXPECT_EQ(back.unknowns, state.unknowns);
  EXPECT_EQ(back.reference, state.reference);
  EXPECT_EQ(back.discharged_m2, state.discharged_m2);
  EXPECT_EQ(back.dt_s, state.dt_s);
  EXPECT_EQ(back.point_history, state.point_history);
  EXPECT_EQ(back.failed_points, state.failed_points);

  Checkpoint missing = c;
  missing.reals.erase("fem.dt_s");
  EXPECT_THROW(dam_run_state(missing), std::invalid_argument);
  Checkpoint two = c;
  two.reals["fem.dt_s"].push_back(1.0);
  try {
    dam_run_state(two);
    FAIL() << "no error";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("fem.dt_s has 2 values"), std::string::npos) << e.what();
  }
}

TEST(FemDamScene, ASeepagePointNarrowerThanTheElementsIsNamed) {
  try {
    dam_model_mesh(scene("[seepage]\nwidth = 0.2\n"));
    FAIL() << "no error";
  } catch (const DamSceneError& e) {
    EXPECT_NE(std::string(e.what()).find("seepage.width = 0.2 m is narrower than the bottom elements (mesh.element_size = 1 m)"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace suffusion::fem
