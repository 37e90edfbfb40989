// `suffusion predict` on dam scenes and `suffusion export --c-header` end to end: the run file
// holds the C++ dam model stepped on the same readings, bad head rows and foreign parameter files
// are refused by name, a head outside the calibrated range is a flag; the installed consumer's
// parameter file is the predictor tests' dam set.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>

#include "cli_run.hpp"
#include "dam_test_params.hpp"
#include "suffusion/common/run_file.hpp"
#include "suffusion/element_files/dam_params_file.hpp"
#include "suffusion/element_files/parameter_keys.hpp"
#include "temp_dir.hpp"

namespace suffusion {
namespace {

using testing::read_file;
using testing::Result;

Result run(const std::string& arguments) { return testing::run_cli(SUFFUSION_CLI, arguments); }

// The dam set of the predictor's tests with two points, as a parameter file; the installed
// consumer's dam_params.toml is this set.
DamParamsFile test_set() {
  DamParamsFile f;
  f.name = "dam-test-4";
  f.model = dam_test::thesis_dam(4);
  f.point_names = {"crest", "slope_toe"};
  f.created_utc = "written by tests/cli/dam_predict_test.cpp from tests/predictor/dam_test_params.hpp";
  return f;
}

// A seasonal head of 0.7 + 0.3 sin(2 pi t / 365) times 4 m every 30 days to day 330, then day 350.
std::string seasonal_scene(const std::string& params) {
  std::string times, heads;
  for (int day = 0; day <= 350; day += day == 330 ? 20 : 30) {
    times += (times.empty() ? "" : ", ") + std::to_string(day);
    heads += (heads.empty() ? "" : ", ") + config::toml_number(4.0 * (0.7 + 0.3 * std::sin(2.0 * M_PI * day / 365.0)));
  }
  return "kind = \"dam\"\nname = \"seasonal\"\nparams = \"" + params + "\"\n\n[head]\ntimes = [" + times +
         "]\nheads = [" + heads + "]\n";
}

TEST(DamPredict, RunFileEqualsTheModelSteppedOnTheSameReadings) {
  testing::TempDir dir;
  write_dam_params_file((dir / "dam.toml").string(), test_set());
  std::ofstream(dir / "seasonal.toml") << seasonal_scene("dam.toml");
  const std::string run_file = (dir / "seasonal.h5").string();
  const Result r = run("predict " + (dir / "seasonal.toml").string() + " -o " + run_file);
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("charts       " + (dir / "seasonal").string() + "-fines.png"), std::string::npos) << r.output;
  EXPECT_TRUE(std::filesystem::exists(dir / "seasonal-settlement.png"));

  const RunReader reader(run_file);
  const std::vector<double> t = reader.series("t").values, h = reader.series("head_drop").values;
  ASSERT_EQ(t.size(), 351u);  // daily, the history's days among them
  DamModelParams params = test_set().model;
  params.initial_head_m = h[0];
  DamModel model(params, DamSettings{});
  const std::vector<double> crest = reader.series("settlement_crest").values;
  const std::vector<double> toe_fines = reader.series("fines_content_slope_toe").values;
  const std::vector<double> cell0 = reader.series("fines_content_cell0").values;
  EXPECT_EQ(crest[0], model.output().settlement_m[0]);
  for (std::size_t k = 1; k < t.size(); ++k) {
    DamOutput out{};
    ASSERT_EQ(model.step({t[k], h[k]}, out), SUFFUSION_OK);
    EXPECT_EQ(crest[k], out.settlement_m[0]) << "day " << t[k] / 86400.0;
    EXPECT_EQ(toe_fines[k], out.fines_content[1]);
    EXPECT_EQ(cell0[k], out.cell_fines_content[0]);
  }
  EXPECT_EQ(h[30], 4.0 * (0.7 + 0.3 * std::sin(2.0 * M_PI * 30.0 / 365.0)));
  EXPECT_GT(crest.back(), crest[1]);
  for (const SummaryValue& v : reader.summary()) {
    if (v.name == "final_settlement_crest") {
      EXPECT_EQ(v.value, crest.back());
    }
  }
}

TEST(DamPredict, ABadHeadCsvRowIsNamedWithFileAndLine) {
  testing::TempDir dir;
  write_dam_params_file((dir / "dam.toml").string(), test_set());
  std::ofstream(dir / "heads.csv") << "time_d,head_m\n0,3\n10,3.5\n20,-1\n";
  std::ofstream(dir / "scene.toml") << "kind = \"dam\"\nname = \"bad\"\nparams = \"dam.toml\"\n[head]\nfile = \"heads.csv\"\n";
  Result r = run("predict " + (dir / "scene.toml").string());
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find((dir / "heads.csv").string() + ":4: head -1 m; accepted: 0 to 1000 m"), std::string::npos)
      << r.output;
  std::ofstream(dir / "heads.csv") << "time_d,head_m\n0,3\n10,3.5\n10,3\n";
  r = run("check " + (dir / "scene.toml").string());
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("heads.csv:4: time 10 d is not after the previous 10 d"), std::string::npos) << r.output;
}

TEST(DamPredict, AParameterFileOfAnotherKindIsRefusedNamingItsKind) {
  testing::TempDir dir;
  std::ofstream(dir / "scene.toml") << seasonal_scene(std::filesystem::absolute("configs/params/hk_cdg_thesis_table6_4.toml").string());
  const Result r = run("predict " + (dir / "scene.toml").string());
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("key 'kind' = \"element_params\": unknown scene kind; accepted: \"dam_params\""),
            std::string::npos) << r.output;
  const Result checked = run("check " + (dir / "scene.toml").string());  // check makes the same check
  EXPECT_EQ(checked.exit_code, 2) << checked.output;
  EXPECT_NE(checked.output.find("the parameter file it names is refused"), std::string::npos) << checked.output;
}

TEST(DamPredict, AHeadOutsideTheCalibratedRangeIsAFlagNotAnError) {
  testing::TempDir dir;
  DamParamsFile set = test_set();
  set.settings.calibrated_head_min_m = 2.0;
  set.settings.calibrated_head_max_m = 3.5;
  write_dam_params_file((dir / "dam.toml").string(), set);
  std::ofstream(dir / "scene.toml") << seasonal_scene("dam.toml");
  const Result r = run("predict " + (dir / "scene.toml").string() + " -o " + (dir / "run.h5").string());
  EXPECT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("warning      the head is outside the calibrated range (2 to 3.5 m)"), std::string::npos)
      << r.output;
  const RunReader reader(dir / "run.h5");
  const std::vector<double> h = reader.series("head_drop").values, flags = reader.series("flags").values;
  for (std::size_t k = 0; k < h.size(); ++k) {
    EXPECT_EQ(flags[k] == SUFFUSION_FLAG_OUTSIDE_CALIBRATION, h[k] < 2.0 || h[k] > 3.5) << "row " << k << ", h = " << h[k];
  }
}

// The installed consumer (tests/install/) predicts from tests/install/consumer/dam_params.toml;
// this keeps it the test set. Rewrite it with
//   SUFFUSION_WRITE_DAM_FIXTURE=1 build/ci/tests/cli/dam_predict_test --gtest_filter='DamExport.*'
TEST(DamExport, TheConsumersParameterFileIsTheTestSet) {
  const std::string fixture = "tests/install/consumer/dam_params.toml";
  if (std::getenv("SUFFUSION_WRITE_DAM_FIXTURE") != nullptr) write_dam_params_file(fixture, test_set());
  EXPECT_EQ(read_file(fixture), dam_params_toml(test_set())) << "rewrite " << fixture << " as this test's comment says";
}

TEST(DamExport, CHeaderHoldsTheSetByDesignators) {
  testing::TempDir dir;
  const Result r = run("export tests/install/consumer/dam_params.toml --c-header -o " + (dir / "dam.h").string());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const std::string header = read_file(dir / "dam.h");
  EXPECT_NE(header.find("static const suffusion_dam_params suffusion_dam_params_dam_test_4 = {\n"), std::string::npos);
  EXPECT_NE(header.find("    .cells[3].area_m2 = 5,\n"), std::string::npos) << header;
  EXPECT_NE(header.find("    .points[1].fines_cell = 3,\n"), std::string::npos) << header;
  EXPECT_NE(header.find("    .soil.critical_friction_angle_rad = "), std::string::npos) << header;
  EXPECT_NE(header.find("static const char* const suffusion_dam_point_names_dam_test_4[] = {\"crest\", \"slope_toe\"};"),
            std::string::npos) << header;
  EXPECT_EQ(run("export configs/params/hk_cdg_thesis_table6_4.toml --c-header").exit_code, 2);
}

}  // namespace
}  // namespace suffusion
