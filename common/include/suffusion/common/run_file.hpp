// Run files: one HDF5 file per reference or predictor run (layout in docs/run-files.md).
//
//   /                 attributes: schema_version, solver, solver_version, git_describe, scene,
//                     scene_toml, seed, threads, created_utc, wall_seconds
//   /series/t         time [s], 1-D, extendible, chunked
//   /series/<name>    one value per time, attributes `units` and `description`
//   /summary/<name>   scalar results, attributes `units` and `description`
//   /checkpoint       external link into RUN.checkpoint.h5 (see checkpoint.hpp)
//
// Rows are buffered and written a chunk at a time. flush() writes what is buffered and asks
// HDF5 to bring the file on disk up to date; commit() flushes and then commits a checkpoint
// that records how many rows it covers, so a restart knows which rows are part of its state.
#pragma once

#include <cstdint>
#include <filesystem>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "suffusion/common/checkpoint.hpp"

namespace suffusion {

inline constexpr std::int64_t run_file_schema_version = 1;

struct RunInfo {
  std::string solver;          // "predictor", "dem_ref", "fem_ref"
  std::string solver_version;
  std::string scene;           // scene name
  std::string scene_toml;      // the scene file, verbatim
  std::int64_t seed = 0;
  std::int64_t threads = 1;
};

struct SeriesSpec {
  std::string name;         // dataset name under /series; not "t"
  std::string units;        // "-" for dimensionless
  std::string description;
};

struct RunWriterOptions {
  std::size_t chunk_rows = 1024;  // rows per HDF5 chunk and per buffered write
  bool overwrite = false;         // replace an existing run file
};

class RunWriter {
 public:
  // Creates the file and its datasets; throws std::runtime_error naming the file on failure.
  RunWriter(const std::filesystem::path& file, const RunInfo& info,
            std::vector<SeriesSpec> series, RunWriterOptions options = {});
  ~RunWriter();  // closes as close() does; errors there are swallowed (call close() to see them)
  RunWriter(const RunWriter&) = delete;
  RunWriter& operator=(const RunWriter&) = delete;

  // One row: the time [s] and one value per series, in the order given at creation.
  // Times must not decrease. Throws std::invalid_argument on a wrong row.
  void append(double time_s, std::span<const double> values);

  void write_summary(const std::string& name, double value, const std::string& units,
                     const std::string& description);

  void flush();
  void commit(Checkpoint checkpoint);  // sets checkpoint.series_rows to the rows written
  void close();

  std::uint64_t rows() const;  // appended so far, buffered ones included
  const std::filesystem::path& path() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

struct SeriesData {
  std::string name;
  std::string units;
  std::string description;
  std::vector<double> values;
};

struct SummaryValue {
  std::string name;
  double value = 0.0;
  std::string units;
  std::string description;
};

// Read access for training, export and tests.
class RunReader {
 public:
  explicit RunReader(const std::filesystem::path& file);  // throws std::runtime_error
  ~RunReader();
  RunReader(const RunReader&) = delete;
  RunReader& operator=(const RunReader&) = delete;

  std::string text_attribute(const std::string& name) const;
  std::int64_t integer_attribute(const std::string& name) const;
  double real_attribute(const std::string& name) const;

  std::vector<std::string> series_names() const;  // "t" first, then in creation order
  SeriesData series(const std::string& name) const;
  std::vector<SummaryValue> summary() const;
  std::optional<Checkpoint> checkpoint() const;

  const std::filesystem::path& path() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace suffusion
