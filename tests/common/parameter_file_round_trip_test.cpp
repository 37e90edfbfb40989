// Every shipped parameter file (configs/params/*.toml) reads, writes back through the table-driven
// writer (erosion_tables, critical_state_table; the dam model's dam_params_toml) and reads again
// to the same bits, whatever the units it was written in.
#include <gtest/gtest.h>

#include <bit>
#include <cstdint>
#include <filesystem>
#include <random>
#include <string>

#include "suffusion/common/config.hpp"
#include "suffusion/element_files/dam_params_file.hpp"
#include "suffusion/element_files/element_params_file.hpp"
#include "suffusion/predictor/parameter_tables.hpp"

namespace suffusion {
namespace {

const config::SchemaRegistry params_kind = {&config::element_params_schema()};
const config::SchemaRegistry any_params_kind = {&config::element_params_schema(), &config::dam_params_schema()};

template <class Entry, std::size_t N, class T>
void expect_same_bits(const Entry (&table)[N], const T& read, const T& again, const std::string& file) {
  for (const Entry& p : table) {
    EXPECT_EQ(std::bit_cast<std::uint64_t>(read.*p.member), std::bit_cast<std::uint64_t>(again.*p.member))
        << file << ": " << p.key << " read " << read.*p.member << ", written and read again " << again.*p.member;
  }
}

TEST(ParameterFiles, EveryShippedFileRoundTripsReadWriteReadToTheSameBits) {
  int files = 0;
  for (const auto& entry : std::filesystem::directory_iterator("configs/params")) {
    if (entry.path().extension() != ".toml") continue;
    ++files;
    const std::string file = entry.path().string();
    if (config::load_scene(file, any_params_kind).schema().kind == "dam_params") {
      const std::string written = dam_params_toml(read_dam_params_file(file));
      const DamParamsFile again = make_dam_params(config::parse_scene(written, file + " (written back)", {&config::dam_params_schema()}));
      EXPECT_EQ(dam_params_toml(again), written) << file;  // every double written with 17 digits: the same text, the same bits
      continue;
    }
    const ElementParamsFile read = make_element_params(config::load_scene(file, params_kind));
    const std::string written = "kind = \"element_params\"\nname = \"" + read.name +
                                "\"\n\n[provenance]\nsource = \"written back\"\n\n" + erosion_tables(read.erosion) +
                                "\n" + critical_state_table(read.soil);
    const ElementParamsFile again = make_element_params(config::parse_scene(written, file + " (written back)", params_kind));
    expect_same_bits(erosion_parameters, read.erosion, again.erosion, file);
    expect_same_bits(critical_state_parameters, read.soil, again.soil, file);
  }
  EXPECT_GE(files, 5) << "configs/params holds the five shipped sets";
}

// The writer's invariant for the fixed factors (kPa, MPa, deg): a value read as v * f and
// written as (v * f) / f reads back to v * f, over 10^5 random values of each.
TEST(ParameterFiles, AValueReadThroughAFactorWritesBackToTheSameBits) {
  std::mt19937_64 random(7);
  std::uniform_real_distribution<double> exponent(-6.0, 6.0);
  for (const double factor : {units::kilopascal, units::megapascal, units::degree}) {
    int differ = 0;
    for (int k = 0; k < 100000; ++k) {
      const double si = std::pow(10.0, exponent(random)) * factor;
      differ += si / factor * factor != si ? 1 : 0;
    }
    EXPECT_EQ(differ, 0) << "factor " << factor;
  }
}

}  // namespace
}  // namespace suffusion
