// Run files: a round trip of series, attributes and summary through HDF5 (bit-identical),
// CSV export that reads back to the same doubles, an independent read with h5py, and the
// reader's refusal of files that are not run files.
#include <gtest/gtest.h>
#include <hdf5.h>
#include <zlib.h>

#include <cmath>
#include <cstdlib>
#include <fstream>
#include <sstream>

#include "deterministic_checkpoint.hpp"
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

// The message of the RunFileError that reading `file` throws; "" when it reads.
std::string refusal(const std::filesystem::path& file) {
  try {
    RunReader reader(file);
  } catch (const RunFileError& e) {
    return e.what();
  }
  return "";
}

TEST(RunFile, ReaderRefusesOtherFiles) {
  TempDir dir;
  EXPECT_NE(refusal(dir / "none.h5").find("does not exist"), std::string::npos);
  EXPECT_NE(refusal(dir.path()).find("is not a regular file"), std::string::npos);
  std::ofstream(dir / "text.h5") << "not hdf5";
  EXPECT_NE(refusal(dir / "text.h5").find("has no run-file header"), std::string::npos) << refusal(dir / "text.h5");
}

// An HDF5 file with a run-file header written here from its documented format (run_file.hpp)
// and only a schema_version attribute (none when version < 0); unsealed: no header at all.
void write_foreign_file(const std::filesystem::path& file, std::int64_t version, bool sealed) {
  const hid_t create = H5Pcreate(H5P_FILE_CREATE);
  if (sealed) H5Pset_userblock(create, 512);
  const hid_t h5 = H5Fcreate(file.c_str(), H5F_ACC_TRUNC, create, H5P_DEFAULT);
  H5Pclose(create);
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
  if (!sealed) return;
  std::ifstream in(file, std::ios::binary);
  std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const std::string content = bytes.substr(512);
  const auto crc = crc32_z(0L, reinterpret_cast<const Bytef*>(content.data()), content.size());
  char header[512] = {};
  std::snprintf(header, sizeof header, "suffusion run file\ncrc32 %08lx\nbytes %zu\n", crc, content.size());
  std::fstream(file, std::ios::in | std::ios::out | std::ios::binary).write(header, sizeof header);
}

TEST(RunFile, ReaderRefusesForeignAndNewerFiles) {
  TempDir dir;
  write_foreign_file(dir / "plain.h5", 1, false);
  write_foreign_file(dir / "no-version.h5", -1, true);
  write_foreign_file(dir / "newer.h5", run_file_schema_version + 1, true);
  EXPECT_NE(refusal(dir / "plain.h5").find("has no run-file header: it was not written by suffusion"),
            std::string::npos) << refusal(dir / "plain.h5");
  EXPECT_NE(refusal(dir / "no-version.h5").find("is not a run file of this layout: no integer attribute "
                                                "'schema_version'"),
            std::string::npos) << refusal(dir / "no-version.h5");
  EXPECT_NE(refusal(dir / "newer.h5").find("run-file schema version 3; this build reads version 2"),
            std::string::npos) << refusal(dir / "newer.h5");
}

// CRC-32 detects every change of one byte: each of 300 spread over a run file, the header's
// included, is refused as damage (or a header no longer read), never read and never a crash.
TEST(RunFile, EveryChangedByteIsRefusedBeforeHdf5ReadsTheFile) {
  TempDir dir;
  const auto file = dir / "run.h5";
  {
    RunWriter writer(file, {"test", "1", "bytes", "kind = \"element\"", 1, 1}, {{"loss", "-", "loss"}});
    for (int k = 0; k < 50; ++k) writer.append(k, std::vector<double>{0.01 * k});
    writer.write_summary("final", 0.5, "-", "final loss");
    writer.commit(testing::deterministic_checkpoint(2));
    writer.close();
  }
  std::ifstream in(file, std::ios::binary);
  const std::string original((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  ASSERT_GT(original.size(), 2000u);
  const auto changed = dir / "changed.h5";
  int refused = 0;
  for (std::size_t k = 0; k < 300; ++k) {
    const std::size_t at = k * (original.size() - 1) / 299;
    std::string bytes = original;
    bytes[at] = static_cast<char>(bytes[at] ^ 0x5a);
    std::ofstream(changed, std::ios::binary | std::ios::trunc) << bytes;
    const std::string why = refusal(changed);
    const bool named = why.find("is damaged") != std::string::npos || why.find("has no run-file header") != std::string::npos;
    EXPECT_TRUE(named) << "byte " << at << ": " << (why.empty() ? "read as if intact" : why);
    refused += named;
  }
  EXPECT_EQ(refused, 300);
  std::ofstream(changed, std::ios::binary | std::ios::trunc) << original.substr(0, original.size() - 1);
  EXPECT_NE(refusal(changed).find("bytes follow its header, which records"), std::string::npos) << refusal(changed);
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
