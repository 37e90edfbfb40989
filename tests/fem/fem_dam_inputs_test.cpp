// The dam scene's head history and watched points: read from the scene's lists or a CSV file
// beside it, every bad history named by its key or its file, line and value; watched points by
// coordinates, one outside the dam named. A short run under a rising head holds the seepage
// point at the history's head at every step.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <sstream>
#include <string>

#include "suffusion/common/config.hpp"
#include "suffusion/common/run_file.hpp"
#include "suffusion/fem/dam_run.hpp"
#include "suffusion/fem/dam_scene.hpp"
#include "suffusion/fem/fem_scene.hpp"
#include "suffusion/predictor/conventions.hpp"
#include "temp_dir.hpp"

namespace suffusion::fem {
namespace {

const std::string header = "kind = \"fem\"\nname = \"dam\"\n";

FemScene scene(const std::string& extra, const std::string& file = "dam.toml") {
  return make_fem_scene(config::parse_scene(header + extra, file, {&config::fem_schema()}));
}

// The message of the scene's error (empty when it loads).
std::string error_of(const std::string& extra, const std::string& file = "dam.toml") {
  try {
    scene(extra, file);
  } catch (const std::exception& e) {
    return e.what();
  }
  return {};
}

void write(const std::filesystem::path& path, const std::string& text) { std::ofstream(path) << text; }

TEST(FemDamInputs, HeadHistoryFromListsIsLinearBetweenItsDaysAndHeldOutside) {
  const FemScene s = scene("[seepage]\nhistory_times = [10, 20]\nhistory_heads = [2, 4]\n");
  EXPECT_EQ(s.head_drop_m.at(0.0), 2.0);
  EXPECT_DOUBLE_EQ(s.head_drop_m.at(15.0 * units::day), 3.0);
  EXPECT_EQ(s.head_drop_m.at(30.0 * units::day), 4.0);
  EXPECT_EQ(scene("").head_drop_m.at(123.0), 4.0);  // seepage.head_drop's default, constant
}

TEST(FemDamInputs, HeadHistoryFromACsvBesideTheScene) {
  testing::TempDir dir;
  write(dir / "heads.csv", "# reservoir readings\ntime_d,head_m\n0,1\n\n100,3\n");
  const FemScene s = scene("[seepage]\nhistory_file = \"heads.csv\"\n", (dir / "dam.toml").string());
  EXPECT_DOUBLE_EQ(s.head_drop_m.at(50.0 * units::day), 2.0);
}

TEST(FemDamInputs, BadHeadHistoriesNameTheirKeyOrFileLineAndValue) {
  testing::TempDir dir;
  const std::string toml = (dir / "dam.toml").string();
  auto from_csv = [&](const std::string& csv) {
    write(dir / "h.csv", csv);
    return error_of("[seepage]\nhistory_file = \"h.csv\"\n", toml);
  };
  const std::string csv = (dir / "h.csv").string();
  EXPECT_NE(from_csv("time_d,head_m\n0,1\n5,2\n4,3\n").find(csv + ":4: time 4 d is not after the previous 5 d"), std::string::npos);
  EXPECT_NE(from_csv("time_d,head_m\n0,nan\n").find(csv + ":2: column 'head_m' = 'nan': not a finite number"), std::string::npos);
  EXPECT_NE(from_csv("time_d,head_m\n0,-1\n").find(csv + ":2: head -1 m; accepted: 0 to 1000 m"), std::string::npos);
  EXPECT_NE(from_csv("time,head_m\n0,1\n").find("the header has no column 'time_d'"), std::string::npos);
  EXPECT_NE(from_csv("time_d,head_m\n0\n").find(csv + ":2: 1 values; the header names 2 columns"), std::string::npos);
  EXPECT_NE(error_of("[seepage]\nhistory_file = \"none.csv\"\n", toml).find("no such CSV file"), std::string::npos);

  EXPECT_NE(error_of("[seepage]\nhistory_times = [0, 10, 10]\nhistory_heads = [1, 2, 3]\n")
                .find("key 'seepage.history_times[2]': time 10 d is not after the previous 10 d"),
            std::string::npos);
  EXPECT_NE(error_of("[seepage]\nhistory_times = [0, 10]\nhistory_heads = [1]\n").find("1 heads for the 2 days"), std::string::npos);
  EXPECT_NE(error_of("[seepage]\nhistory_times = [0]\nhistory_heads = [-2]\n").find("seepage.history_heads"), std::string::npos);
  EXPECT_NE(error_of("[seepage]\nhead_drop = 3\nhistory_times = [0]\nhistory_heads = [2]\n")
                .find("key 'seepage.head_drop' and a head history are both given"),
            std::string::npos);
}

TEST(FemDamInputs, WatchedPointsByCoordinates) {
  const FemScene by_default = scene("");
  ASSERT_EQ(by_default.watched.size(), 4u);
  EXPECT_EQ(by_default.watched[0].name, "crest");
  EXPECT_EQ(by_default.watched[0].y_m, 10.5);
  EXPECT_EQ(by_default.watched[2].x_m, 16.0);  // the slope toe: 4 m half crest, 1:2 over 6 m

  const FemScene two = scene("[output]\nwatch_names = \"p1 p2\"\nwatch_x = [2, 20]\nwatch_y = [1, 3]\n");
  ASSERT_EQ(two.watched.size(), 2u);
  EXPECT_EQ(two.watched[1].name, "p2");
  EXPECT_EQ(watched_nodes(two, dam_model_mesh(two)).size(), 2u);

  EXPECT_NE(error_of("[output]\nwatch_names = \"p1 p2\"\nwatch_x = [2]\nwatch_y = [1]\n").find("one x and one y per name"),
            std::string::npos);
  EXPECT_NE(error_of("[output]\nwatch_names = \"p1 p1\"\nwatch_x = [2, 3]\nwatch_y = [1, 1]\n").find("'p1' is named twice"),
            std::string::npos);
  const FemScene above = scene("[output]\nwatch_names = \"sky\"\nwatch_x = [20]\nwatch_y = [9]\n");
  try {
    watched_nodes(above, dam_model_mesh(above));
    FAIL() << "no error";
  } catch (const DamSceneError& e) {
    EXPECT_NE(std::string(e.what()).find("watched point 'sky' at (20, 9) m is"), std::string::npos) << e.what();
  }
}

TEST(FemDamInputs, TheSeepagePointFollowsTheHeadHistoryAtEveryStep) {
  testing::TempDir dir;
  const FemScene s = scene("[seepage]\nhistory_times = [0, 2, 4]\nhistory_heads = [1, 3, 2]\n[time]\nduration = 5\n"
                           "[output]\ntimes = []\nfile = \"" + (dir / "run.h5").string() + "\"\n");
  std::ostringstream out, progress;
  DamRunOptions options;
  options.progress = ProgressStyle::quiet;
  const DamRunResult run = run_dam(s, options, out, progress);
  const RunReader reader(run.run_file);
  const std::vector<double> t = reader.series("t").values;
  const std::vector<double> head = reader.series("head_drop").values;
  const std::vector<double> piezometer = reader.series("piezometer_head_seepage_point").values;
  const std::vector<double> discharge = reader.series("discharge").values;
  bool met_the_corner = false;
  for (std::size_t k = 0; k < t.size(); ++k) {
    EXPECT_DOUBLE_EQ(head[k], s.head_drop_m.at(t[k])) << "row " << k;
    EXPECT_NEAR(piezometer[k], -head[k], 1e-12) << "row " << k;  // the fixed pressure over rho_f g
    EXPECT_GT(discharge[k], 0.0) << "row " << k;
    met_the_corner |= t[k] == 2.0 * units::day;  // a step ends on the history's corner
  }
  EXPECT_TRUE(met_the_corner);
}

}  // namespace
}  // namespace suffusion::fem
