// `suffusion fem` end to end on the coarse dam scene (configs/scenes/fem/dam-coarse.toml,
// about a minute on 2 cores): the run file, the fields of each output day and the charts are
// written, the fines budget closes, and the trends of thesis §7.5 that the erosion fields carry:
//  - the eroded zone grows from the seepage point: its reach and its share of the nodes rise
//    from day 150 to day 350;
//  - fines loss is slower farther from the seepage point: the watched nodes (seepage point,
//    slope crest, slope toe) lose a quarter of their erodible fines in the order of their
//    distance from it;
//  - erosion settles the slope: the toe keeps settling while its fines go (day 150 to 350);
//  - displacement lags fines loss (thesis Fig 7.5): the toe reaches 90 % of its final
//    settlement more than 10 days after 90 % of its final fines loss;
//  - the shear path summaries equal their recomputation from the day-350 fields file;
// a short dam run killed (SIGKILL) after a checkpoint and resumed with --resume ends with the
// series of an uninterrupted run, bit for bit; and a run whose step cannot be taken (a first step of two
// days, which diverges, and a smallest step too large to cut to) fails with a message naming
// the time, keeps its last converged state (checkpoint, fields file) and goes on from it when
// resumed with a smaller smallest step.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <sys/wait.h>

#include <Eigen/Core>
#include <hdf5.h>

#include "cli_process.hpp"
#include "suffusion/common/run_file.hpp"
#include "temp_dir.hpp"

namespace suffusion {
namespace {

std::map<std::string, double> summary_of(const RunReader& run) {
  std::map<std::string, double> out;
  for (const SummaryValue& v : run.summary()) out[v.name] = v.value;
  return out;
}

// The first time [d] at which a series falls below `level`; infinity if never.
double first_time_below(const std::vector<double>& t, const std::vector<double>& values, double level) {
  for (std::size_t k = 0; k < values.size(); ++k) {
    if (values[k] < level) return t[k] / 86400.0;
  }
  return HUGE_VAL;
}

// A dataset of a fields file, flattened.
template <class T>
std::vector<T> read_dataset(hid_t file, const char* name, hid_t type) {
  const hid_t dataset = H5Dopen2(file, name, H5P_DEFAULT);
  EXPECT_GE(dataset, 0) << name;
  const hid_t space = H5Dget_space(dataset);
  std::vector<T> values(static_cast<std::size_t>(H5Sget_simple_extent_npoints(space)));
  EXPECT_GE(H5Dread(dataset, type, H5S_ALL, H5S_ALL, H5P_DEFAULT, values.data()), 0) << name;
  H5Sclose(space);
  H5Dclose(dataset);
  return values;
}

// shear_path_ratio_* recomputed from a day's fields file: the corner nodes' plastic shear strain
// within 1 m of the straight path from the seepage point to `end`, over the mean of the nodes
// whose f_c is below the eroded level (0.35 for this scene).
double shear_path_ratio_from_fields(const std::filesystem::path& fields, const Eigen::Vector2d& end) {
  const hid_t file = H5Fopen(fields.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
  EXPECT_GE(file, 0) << fields;
  const std::vector<double> xy = read_dataset<double>(file, "/mesh/geometry", H5T_NATIVE_DOUBLE);
  const std::vector<long long> topology = read_dataset<long long>(file, "/mesh/topology", H5T_NATIVE_LLONG);
  const std::vector<double> shear = read_dataset<double>(file, "/step0/plastic_shear_strain", H5T_NATIVE_DOUBLE);
  const std::vector<double> fines = read_dataset<double>(file, "/step0/fines_content", H5T_NATIVE_DOUBLE);
  H5Fclose(file);
  std::vector<bool> corner(shear.size(), false);
  for (std::size_t k = 0; k < topology.size(); ++k) {
    if (k % 8 < 4) corner[static_cast<std::size_t>(topology[k])] = true;
  }
  const Eigen::Vector2d seepage(0.0, 0.0), path = end - seepage;
  double zone_sum = 0.0, zone_count = 0.0, path_sum = 0.0, path_count = 0.0;
  for (std::size_t n = 0; n < shear.size(); ++n) {
    if (!corner[n]) continue;
    const Eigen::Vector2d x(xy[2 * n], xy[2 * n + 1]);
    if (fines[n] < 0.35) {
      zone_sum += shear[n];
      ++zone_count;
    }
    const double along = std::clamp((x - seepage).dot(path) / path.squaredNorm(), 0.0, 1.0);
    if ((x - seepage - along * path).norm() <= 1.0) {
      path_sum += shear[n];
      ++path_count;
    }
  }
  return path_sum / path_count / (zone_sum / zone_count);
}

TEST(FemCli, DamCoarseErodesFromTheSeepagePointOutward) {
  testing::TempDir dir;
  const auto run_file = dir / "dam.h5";
  const std::string command = std::string(SUFFUSION_CLI) + " -q fem configs/scenes/fem/dam-coarse.toml -o " +
                              run_file.string() + " > " + (dir / "log.txt").string() + " 2>&1";
  ASSERT_EQ(std::system(command.c_str()), 0) << std::ifstream(dir / "log.txt").rdbuf();
  for (const char* day : {"150", "250", "300", "350"}) {
    EXPECT_TRUE(std::filesystem::exists(dir / (std::string("dam-day") + day + ".xdmf"))) << day;
    EXPECT_TRUE(std::filesystem::exists(dir / (std::string("dam-day") + day + ".h5"))) << day;
  }
  for (const char* chart : {"dam-fines.png", "dam-settlement.png", "dam-fines-map.png", "dam-shear-map.png"}) {
    EXPECT_GT(std::filesystem::file_size(dir / chart), 1000u) << chart;
  }

  const RunReader run(run_file);
  ASSERT_TRUE(run.complete());
  const std::map<std::string, double> s = summary_of(run);
  EXPECT_LE(std::abs(s.at("fines_budget_error")), 1e-8);
  const SeriesData budget = run.series("fines_budget_error");
  for (const double e : budget.values) ASSERT_LE(std::abs(e), 1e-8);
  EXPECT_GT(s.at("eroded_fraction"), 0.05);
  EXPECT_NEAR(s.at("discharged_fraction"), s.at("eroded_fraction"), 0.01) << "eroded fines leave, few stay suspended";

  EXPECT_LT(s.at("eroded_zone_reach_day150"), s.at("eroded_zone_reach_day350"));
  EXPECT_LE(s.at("eroded_zone_reach_day150"), s.at("eroded_zone_reach_day250"));
  EXPECT_LT(s.at("eroded_node_share_day150"), s.at("eroded_node_share_day250"));
  EXPECT_LT(s.at("eroded_node_share_day250"), s.at("eroded_node_share_day350"));

  const std::vector<double> t = run.series("t").values;
  const double level = 0.4 - 0.25 * (0.4 - 0.2);
  std::vector<std::pair<double, double>> distance_and_time;
  for (const char* key : {"seepage_point", "slope_crest", "slope_toe"}) {
    distance_and_time.emplace_back(s.at(std::string("distance_to_seepage_point_") + key),
                                   first_time_below(t, run.series(std::string("fines_content_") + key).values, level));
  }
  const std::vector<double> toe = run.series("settlement_slope_toe").values;
  auto at_day = [&](const std::vector<double>& v, double day) {
    const auto k = std::lower_bound(t.begin(), t.end(), day * 86400.0) - t.begin();
    return v[static_cast<std::size_t>(std::min<std::ptrdiff_t>(k, static_cast<std::ptrdiff_t>(v.size()) - 1))];
  };
  EXPECT_GT(at_day(toe, 350.0), 1.5 * at_day(toe, 150.0)) << "the toe must settle on as it erodes";
  EXPECT_GT(at_day(toe, 150.0), 0.0);
  EXPECT_GT(s.at("t90_settlement_slope_toe"), s.at("t90_fines_loss_slope_toe") + 10.0)
      << "the toe's settlement must lag its fines loss";
  // The shear path summaries against the day-350 fields (the dam's geometry: seepage point at
  // the symmetry plane's bottom, crest edge 4 m out on the 10.5 m top, toe 16 m out on the
  // 4.5 m ground).
  EXPECT_NEAR(s.at("shear_path_ratio_slope_crest_day350"),
              shear_path_ratio_from_fields(dir / "dam-day350.h5", Eigen::Vector2d(4.0, 10.5)), 1e-12);
  EXPECT_NEAR(s.at("shear_path_ratio_slope_toe_day350"),
              shear_path_ratio_from_fields(dir / "dam-day350.h5", Eigen::Vector2d(16.0, 4.5)), 1e-12);
  std::sort(distance_and_time.begin(), distance_and_time.end());
  for (std::size_t k = 1; k < distance_and_time.size(); ++k) {
    EXPECT_LT(distance_and_time[k - 1].second, distance_and_time[k].second)
        << "the node " << distance_and_time[k].first << " m from the seepage point loses its fines before the one "
        << distance_and_time[k - 1].first << " m from it";
  }
}

// Killed once its run file holds a checkpoint past the start (checkpoints every 5 steps), then
// resumed.
TEST(FemCli, KilledAndResumedEqualsAnUninterruptedRun) {
  testing::TempDir dir;
  const auto scene = dir / "short.toml";
  std::ofstream(scene) << "kind = \"fem\"\nname = \"short\"\n[time]\nduration = 80.0\n"
                          "[output]\ntimes = [10.0, 80.0]\ncheckpoint_steps = 5\n";
  const auto run = [&](const std::filesystem::path& file, const std::vector<std::string>& more = {}) {
    std::vector<std::string> arguments{"-q", "fem", scene.string(), "-o", file.string()};
    arguments.insert(arguments.end(), more.begin(), more.end());
    return testing::start_process(SUFFUSION_CLI, arguments, {dir / "log.txt", {}});
  };
  ASSERT_EQ(testing::wait_for(run(dir / "full.h5")), 0);
  ASSERT_TRUE(testing::kill_when(run(dir / "killed.h5"), dir / "killed.h5",
                                 [](const Checkpoint& c) { return c.time_s > 0.0; }))
      << "the run ended before it was killed";
  {
    const RunReader killed(dir / "killed.h5");
    ASSERT_FALSE(killed.complete()) << "the run ended before it was killed";
  }
  ASSERT_EQ(testing::wait_for(run(dir / "killed.h5", {"--resume"})), 0) << std::ifstream(dir / "log.txt").rdbuf();
  const RunReader full(dir / "full.h5"), resumed(dir / "killed.h5");
  ASSERT_TRUE(resumed.complete());
  for (const std::string& name : full.series_names()) {
    if (name == "step_wall_s") continue;  // the machine's time, not the run's
    EXPECT_EQ(full.series(name).values, resumed.series(name).values) << name;
  }
  EXPECT_EQ(summary_of(full).at("eroded_fraction"), summary_of(resumed).at("eroded_fraction"));
}

TEST(FemCli, AStepThatCannotBeTakenKeepsTheLastConvergedStateToResumeFrom) {
  testing::TempDir dir;
  const std::string scene = "kind = \"fem\"\nname = \"stiff\"\n[output]\ntimes = [10.0]\n"
                            "[time]\nduration = 10.0\ninitial_step = 1.7e5\n";
  const auto failing = dir / "failing.toml", finer = dir / "finer.toml";
  std::ofstream(failing) << scene << "min_step = 1.0e5\n";
  std::ofstream(finer) << scene << "min_step = 1.0\n";
  const auto run_file = dir / "stiff.h5", log = dir / "log.txt";
  const std::string cli = std::string(SUFFUSION_CLI) + " -q fem ";
  const std::string to_log = " -o " + run_file.string() + " > " + log.string() + " 2>&1";
  const int status = std::system((cli + failing.string() + to_log).c_str());
  ASSERT_TRUE(WIFEXITED(status));
  EXPECT_EQ(WEXITSTATUS(status), 1);
  std::stringstream message;
  message << std::ifstream(log).rdbuf();
  EXPECT_NE(message.str().find("erosion step at t = 0 s"), std::string::npos) << message.str();
  EXPECT_NE(message.str().find("the time step cannot be cut below 100000"), std::string::npos) << message.str();
  {
    const RunReader failed(run_file);
    EXPECT_FALSE(failed.complete());
    ASSERT_TRUE(failed.checkpoint().has_value());
    EXPECT_EQ(failed.checkpoint()->time_s, 0.0);  // the undrained start, the last converged state
    EXPECT_EQ(failed.series("t").values.size(), 1u);
  }
  const auto last_fields = dir / "stiff-last.h5";
  ASSERT_TRUE(std::filesystem::exists(dir / "stiff-last.xdmf"));
  const hid_t file = H5Fopen(last_fields.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
  ASSERT_GE(file, 0);
  EXPECT_GT(H5Lexists(file, "/step0/plastic_shear_strain", H5P_DEFAULT), 0);
  H5Fclose(file);

  ASSERT_EQ(std::system((cli + finer.string() + to_log + " --resume").c_str()), 0) << std::ifstream(log).rdbuf();
  const RunReader resumed(run_file);
  EXPECT_TRUE(resumed.complete());
  EXPECT_NEAR(resumed.series("t").values.back(), 10.0 * 86400.0, 1e-6);
}

}  // namespace
}  // namespace suffusion
