// Run files: a round trip of series, attributes and summary through HDF5 (bit-identical),
// CSV export that reads back to the same doubles, an independent read with h5py, and the
// reader's refusal of files that are not run files.
#include <gtest/gtest.h>
#include <hdf5.h>

#include <cmath>
#include <cstdlib>
#include <fstream>
#include <sstream>

#include "python_check.hpp"
#include "suffusion/common/run_file.hpp"
#include "suffusion/common/series_csv.hpp"
#include "temp_dir.hpp"

namespace suffusion {
namespace {

using testing::TempDir;

constexpr std::size_t rows = 2500;  // more than two chunks of 1024 and not a multiple of it

RunInfo test_info() {
  return {"test", "1.2.3", "round-trip", "kind = \"element\"\nname = \"round-trip\"\n", 42, 2};
}

double value_of(std::size_t row, std::size_t column) {
  return std::sin(0.001 * static_cast<double>(row) + static_cast<double>(column)) / 3.0;
}

void write_test_file(const std::filesystem::path& file) {
  RunWriter writer(file, test_info(),
                   {{"mass_loss_ratio", "-", "eroded fines / initial fines"},
                    {"hydraulic_gradient", "-", "i"}});
  for (std::size_t r = 0; r < rows; ++r) {
    const double values[] = {value_of(r, 0), value_of(r, 1)};
    writer.append(0.5 * static_cast<double>(r), values);
  }
  writer.write_summary("final_mass_loss", 0.125, "-", "mass loss ratio at the end");
  writer.write_summary("critical_gradient", 1.75, "-", "gradient at onset");
  writer.close();
}

TEST(RunFile, RoundTripIsBitIdentical) {
  TempDir dir;
  const auto file = dir / "run.h5";
  write_test_file(file);

  const RunReader run(file);
  EXPECT_EQ(run.integer_attribute("schema_version"), run_file_schema_version);
  EXPECT_EQ(run.text_attribute("solver"), "test");
  EXPECT_EQ(run.text_attribute("solver_version"), "1.2.3");
  EXPECT_EQ(run.text_attribute("scene"), "round-trip");
  EXPECT_EQ(run.text_attribute("scene_toml"), test_info().scene_toml);
  EXPECT_EQ(run.integer_attribute("seed"), 42);
  EXPECT_EQ(run.integer_attribute("threads"), 2);
  EXPECT_FALSE(run.text_attribute("git_describe").empty());
  EXPECT_EQ(run.text_attribute("created_utc").size(), 20u);  // 2026-01-01T00:00:00Z
  EXPECT_GE(run.real_attribute("wall_seconds"), 0.0);
  EXPECT_TRUE(run.complete());

  ASSERT_EQ(run.series_names(),
            (std::vector<std::string>{"t", "mass_loss_ratio", "hydraulic_gradient"}));
  const SeriesData t = run.series("t");
  const SeriesData loss = run.series("mass_loss_ratio");
  const SeriesData gradient = run.series("hydraulic_gradient");
  EXPECT_EQ(t.units, "s");
  EXPECT_EQ(loss.units, "-");
  EXPECT_EQ(loss.description, "eroded fines / initial fines");
  ASSERT_EQ(t.values.size(), rows);
  ASSERT_EQ(loss.values.size(), rows);
  for (std::size_t r = 0; r < rows; ++r) {
    ASSERT_EQ(t.values[r], 0.5 * static_cast<double>(r)) << r;
    ASSERT_EQ(loss.values[r], value_of(r, 0)) << r;
    ASSERT_EQ(gradient.values[r], value_of(r, 1)) << r;
  }
  const auto summary = run.summary();
  ASSERT_EQ(summary.size(), 2u);
  EXPECT_EQ(summary[0].name, "final_mass_loss");
  EXPECT_EQ(summary[0].value, 0.125);
  EXPECT_EQ(summary[1].name, "critical_gradient");
  EXPECT_EQ(summary[1].value, 1.75);
}

TEST(RunFile, RowsReachTheFileAtFlushAndCommit) {
  TempDir dir;
  const auto file = dir / "run.h5";
  RunWriter writer(file, test_info(), {{"x", "m", "position"}});
  EXPECT_EQ(RunReader(file).series("x").values.size(), 0u);  // created at once, empty
  const double v[] = {2.0};
  for (int r = 0; r < 10; ++r) writer.append(r, v);
  EXPECT_EQ(RunReader(file).series("x").values.size(), 0u);  // buffered
  writer.flush();
  EXPECT_EQ(RunReader(file).series("x").values.size(), 10u);
  EXPECT_FALSE(RunReader(file).checkpoint().has_value());
  writer.append(10, v);
  Checkpoint state;
  state.step = 11;
  state.reals["x"] = {2.0};
  writer.commit(state);
  const RunReader run(file);
  EXPECT_EQ(run.series("x").values.size(), 11u);
  EXPECT_FALSE(run.complete());
  const auto checkpoint = run.checkpoint();
  ASSERT_TRUE(checkpoint.has_value());
  EXPECT_EQ(checkpoint->series_rows, 11u);
  EXPECT_EQ(checkpoint->step, 11);
  EXPECT_EQ(checkpoint->reals.at("x"), std::vector<double>{2.0});
  writer.close();
  EXPECT_TRUE(RunReader(file).complete());
}

TEST(RunFile, WriterDestroyedWithoutCloseKeepsItsRowsAsIncomplete) {
  TempDir dir;
  const auto file = dir / "run.h5";
  {
    RunWriter writer(file, test_info(), {{"x", "m", "position"}});
    const double v[] = {1.0};
    writer.append(0.0, v);
  }
  const RunReader run(file);
  EXPECT_FALSE(run.complete());
  EXPECT_EQ(run.series("x").values.size(), 1u);
}

TEST(RunFile, CsvExportReadsBackToTheSameDoubles) {
  TempDir dir;
  const auto file = dir / "run.h5";
  write_test_file(file);
  std::ostringstream csv;
  write_series_csv(RunReader(file), csv);
  std::istringstream in(csv.str());
  std::string line;
  std::getline(in, line);
  EXPECT_EQ(line, "t [s],mass_loss_ratio [-],hydraulic_gradient [-]");
  std::size_t r = 0;
  while (std::getline(in, line)) {
    std::istringstream fields(line);
    std::string a, b, c;
    std::getline(fields, a, ',');
    std::getline(fields, b, ',');
    std::getline(fields, c, ',');
    ASSERT_EQ(std::stod(a), 0.5 * static_cast<double>(r));
    ASSERT_EQ(std::stod(b), value_of(r, 0));
    ASSERT_EQ(std::stod(c), value_of(r, 1));
    ++r;
  }
  EXPECT_EQ(r, rows);

  std::ostringstream summary;
  write_summary_csv(RunReader(file), summary);
  EXPECT_EQ(summary.str(),
            "name,value,units,description\n"
            "final_mass_loss,0.125,-,mass loss ratio at the end\n"
            "critical_gradient,1.75,-,gradient at onset\n");
}

TEST(RunFile, WrongRowsAreRejected) {
  TempDir dir;
  RunWriter writer(dir / "run.h5", test_info(), {{"x", "m", "position"}});
  const double one[] = {1.0};
  const double two[] = {1.0, 2.0};
  writer.append(1.0, one);
  EXPECT_THROW(writer.append(2.0, two), std::invalid_argument);
  EXPECT_THROW(writer.append(0.5, one), std::invalid_argument);  // time goes back
  EXPECT_THROW(writer.append(NAN, one), std::invalid_argument);
  EXPECT_THROW(RunWriter(dir / "bad.h5", test_info(), {{"t", "s", "clashes with time"}}),
               std::invalid_argument);
}

TEST(RunFile, ExistingFileIsNotOverwrittenUnlessAsked) {
  TempDir dir;
  const auto file = dir / "run.h5";
  write_test_file(file);
  EXPECT_THROW(RunWriter(file, test_info(), {}), std::runtime_error);
  RunWriterOptions overwrite;
  overwrite.overwrite = true;
  RunWriter(file, test_info(), {}, overwrite).close();
  EXPECT_EQ(RunReader(file).series_names(), std::vector<std::string>{"t"});
}

TEST(RunFile, ReaderRefusesOtherFiles) {
  TempDir dir;
  try {
    RunReader missing(dir / "none.h5");
    FAIL();
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("does not exist"), std::string::npos) << e.what();
  }
  std::ofstream(dir / "text.h5") << "not hdf5";
  try {
    RunReader text(dir / "text.h5");
    FAIL();
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("cannot open HDF5 file"), std::string::npos) << e.what();
  }
}

// Writes an HDF5 file that has only a schema_version attribute (none when version < 0).
void write_foreign_file(const std::filesystem::path& file, std::int64_t version) {
  const hid_t h5 = H5Fcreate(file.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT);
  ASSERT_GE(h5, 0);
  if (version >= 0) {
    const hid_t space = H5Screate(H5S_SCALAR);
    const hid_t attribute =
        H5Acreate2(h5, "schema_version", H5T_NATIVE_INT64, space, H5P_DEFAULT, H5P_DEFAULT);
    H5Awrite(attribute, H5T_NATIVE_INT64, &version);
    H5Aclose(attribute);
    H5Sclose(space);
  }
  H5Fclose(h5);
}

TEST(RunFile, ReaderRefusesForeignAndNewerFiles) {
  TempDir dir;
  write_foreign_file(dir / "plain.h5", -1);
  write_foreign_file(dir / "newer.h5", run_file_schema_version + 1);
  try {
    RunReader plain(dir / "plain.h5");
    FAIL();
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("is not a suffusion run file (no schema_version)"),
              std::string::npos) << e.what();
  }
  try {
    RunReader newer(dir / "newer.h5");
    FAIL();
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("has run-file schema version 2; this build reads "
                                         "versions 1 to 1"),
              std::string::npos) << e.what();
  }
}

// An independent implementation (h5py) reads what the writer wrote.
TEST(RunFile, H5pyReadsTheRunFile) {
  ASSERT_TRUE(testing::python_imports("h5py", "python3-h5py"));
  TempDir dir;
  const auto file = dir / "run.h5";
  write_test_file(file);
  const std::string command = std::string(testing::python) + " " + SUFFUSION_H5PY_SCRIPT + " " +
                              file.string() + " " + std::to_string(rows);
  EXPECT_EQ(std::system(command.c_str()), 0) << command;
}

}  // namespace
}  // namespace suffusion
