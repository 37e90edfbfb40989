// Dam parameter files (kind = "dam_params"): a set written and read back is the same set, bit for
// bit; settings left out take their defaults; a file of another kind is refused naming its kind; a bad value is named by its key, whether
// the schema or the model's check finds it.
#include <gtest/gtest.h>

#include <bit>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <fstream>

#include "dam_test_params.hpp"
#include "suffusion/element_files/dam_params_file.hpp"
#include "temp_dir.hpp"

namespace suffusion {
namespace {

DamParamsFile fitted_set() {
  DamParamsFile f;
  f.name = "dam-test";
  f.model = dam_test::thesis_dam(5);
  f.model.points[1].settlement_per_shear_strain[3] = -0.0;  // the sign of a zero survives
  f.model.cells[2].gradient_per_head = 0.1 + 0.2;           // all 17 digits matter
  f.settings = {0.5 * 86400.0, 1.0 / 3.0, 4.5, 0.05};
  f.point_names = {"crest", "slope_toe"};
  f.training_runs = "dam-steady, dam-rising";
  f.held_out_runs = "dam-seasonal";
  f.sweep = "dam \"coarse\"";  // quotes and backslashes are escaped
  f.git_describe = "v0.3.0-12-gabc\\def";
  f.created_utc = "2027-01-02T03:04:05Z";
  f.quality = {{"rms_settlement_crest_m", 1.2345678901234567e-4}, {"r2_settlement", -0.0}};
  return f;
}

void expect_same(const DamParamsFile& a, const DamParamsFile& b) {
  const suffusion_dam_params ca = dam_test::to_c(a.model), cb = dam_test::to_c(b.model);
  EXPECT_EQ(std::memcmp(&ca, &cb, sizeof ca), 0);
  EXPECT_EQ(a.model.soil.suffusion_strains, b.model.soil.suffusion_strains);
  EXPECT_EQ(std::bit_cast<std::uint64_t>(a.settings.calibrated_head_min_m),
            std::bit_cast<std::uint64_t>(b.settings.calibrated_head_min_m));
  EXPECT_EQ(a.settings.max_step_s, b.settings.max_step_s);
  EXPECT_EQ(a.settings.calibrated_head_max_m, b.settings.calibrated_head_max_m);
  EXPECT_EQ(a.settings.max_erosion_per_step, b.settings.max_erosion_per_step);
  EXPECT_EQ(a.name, b.name);
  EXPECT_EQ(a.point_names, b.point_names);
  EXPECT_EQ(a.training_runs, b.training_runs);
  EXPECT_EQ(a.held_out_runs, b.held_out_runs);
  EXPECT_EQ(a.sweep, b.sweep);
  EXPECT_EQ(a.git_describe, b.git_describe);
  EXPECT_EQ(a.created_utc, b.created_utc);
  ASSERT_EQ(a.quality.size(), b.quality.size());
  for (std::size_t k = 0; k < a.quality.size(); ++k) {
    EXPECT_EQ(a.quality[k].first, b.quality[k].first);
    EXPECT_EQ(std::bit_cast<std::uint64_t>(a.quality[k].second), std::bit_cast<std::uint64_t>(b.quality[k].second));
  }
}

std::string error_of(const std::string& path) {
  try {
    read_dam_params_file(path);
  } catch (const config::ConfigError& e) {
    return e.what();
  }
  return "(read without an error)";
}

// `text` with the line starting `prefix` replaced by `line`.
std::string with_line(std::string text, const std::string& prefix, const std::string& line) {
  const std::size_t at = text.find("\n" + prefix) + 1;
  return text.replace(at, text.find('\n', at) - at, line);
}

TEST(DamParamsFile, WrittenAndReadBackIsTheSameSetBitForBit) {
  testing::TempDir dir;
  const DamParamsFile set = fitted_set();
  const std::string file = (dir / "dam-test.toml").string();
  write_dam_params_file(file, set);
  const DamParamsFile read = read_dam_params_file(file);
  expect_same(set, read);
  EXPECT_EQ(dam_params_toml(read), dam_params_toml(set));
  EXPECT_TRUE(std::signbit(read.model.points[1].settlement_per_shear_strain[3]));
}

// The settings say how the model steps, not what was fitted: a file without them (one written
// before max_erosion_per_step existed) takes DamSettings' defaults.
TEST(DamParamsFile, SettingsLeftOutTakeTheirDefaults) {
  testing::TempDir dir;
  std::string text = dam_params_toml(fitted_set());
  for (const char* key : {"max_step = ", "calibrated_head_min = ", "calibrated_head_max = ", "max_erosion_per_step = "}) {
    const std::size_t at = text.find(std::string("\n") + key) + 1;
    text.erase(at, text.find('\n', at) + 1 - at);
  }
  std::ofstream(dir / "old.toml") << text;
  const DamParamsFile read = read_dam_params_file((dir / "old.toml").string());
  const DamSettings defaults;
  EXPECT_EQ(read.settings.max_step_s, defaults.max_step_s);
  EXPECT_EQ(read.settings.calibrated_head_min_m, defaults.calibrated_head_min_m);
  EXPECT_EQ(read.settings.calibrated_head_max_m, defaults.calibrated_head_max_m);
  EXPECT_EQ(read.settings.max_erosion_per_step, defaults.max_erosion_per_step);
}

TEST(DamParamsFile, AFileOfAnotherKindIsRefusedNamingItsKind) {
  EXPECT_NE(error_of("configs/params/hk_cdg_thesis_table6_4.toml")
                .find("key 'kind' = \"element_params\": unknown scene kind; accepted: \"dam_params\""),
            std::string::npos)
      << error_of("configs/params/hk_cdg_thesis_table6_4.toml");
}

TEST(DamParamsFile, ABadValueIsNamedByItsKey) {
  testing::TempDir dir;
  const std::string text = dam_params_toml(fitted_set());
  const auto error_with = [&](const std::string& prefix, const std::string& line) {
    std::ofstream(dir / "bad.toml") << with_line(text, prefix, line);
    return error_of((dir / "bad.toml").string());
  };
  // The schema: a negative area, at its line.
  std::string e = error_with("area = ", "area = [4, 4, -1, 4, 4]");
  EXPECT_NE(e.find("key 'cells.area[2]' = -1 m^2: out of range; accepted: cells.area[k] > 0 m^2"), std::string::npos) << e;
  // The model's check: q above the peak strength of the cell's p'.
  e = error_with("deviatoric_stress = ", "deviatoric_stress = [8000, 1e6, 8000, 8000, 8000]");
  EXPECT_NE(e.find("key 'cells.deviatoric_stress[1]' = 1e+06 Pa: accepted 0 <= x < "), std::string::npos) << e;
  // The lists' shapes.
  e = error_with("piezometer_per_head = ", "piezometer_per_head = [0.3]");
  EXPECT_NE(e.find("key 'points.piezometer_per_head' holds 1 values; accepted: 2, one per point of points.names"),
            std::string::npos) << e;
}

}  // namespace
}  // namespace suffusion
