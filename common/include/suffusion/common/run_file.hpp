// Run files: one HDF5 file per reference or predictor run.
//
//   bytes 0-511       a text header (an HDF5 user block): the CRC-32 and length of the rest,
//                     written at every commit and checked before HDF5 reads the file
//   /                 attributes: schema_version, solver, solver_version, git_describe, scene,
//                     scene_toml, seed, threads, created_utc, wall_seconds, complete (0 or 1)
//   /series/t         time [s], 1-D, extendible, chunked
//   /series/<name>    one value per time, attributes `units` and `description`
//   /summary/<name>   scalar results, attributes `units` and `description`
//   /checkpoint       the restart state of the last commit (checkpoint.hpp), if any
//
// Crash safety: rows are buffered in memory, and every flush() or commit() writes the whole
// file anew beside the old one and renames it over it (atomic_file.hpp). The file on disk is
// therefore always one complete commit: a run killed at any moment loses only the rows since
// its last flush, and its checkpoint always matches its series. (An HDF5 file extended in
// place is not readable after a kill that lands between two of its flushes.) The cost is a
// rewrite per commit, linear in the rows held: commit at intervals, not every row.
#pragma once

#include <cstdint>
#include <filesystem>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "suffusion/common/bad_input.hpp"
#include "suffusion/common/checkpoint.hpp"

namespace suffusion {

// 2: the checksummed header (schema 1 files had none, and are refused as unverifiable).
inline constexpr std::int64_t run_file_schema_version = 2;

// A run file that cannot be read as one: missing, not sealed, damaged, or of another layout.
// Input the user can fix (exit code 2), never a crash inside HDF5.
class RunFileError : public BadInput {
 public:
  using BadInput::BadInput;
};

// The most rows a run file's series hold: scenes are refused, before the run, when their output
// settings would write more, and RunWriter::append refuses the row past it.
inline constexpr std::uint64_t max_series_rows = 1'000'000;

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
  std::size_t chunk_rows = 1024;  // rows per HDF5 chunk of each series
  bool overwrite = false;         // replace an existing run file
};

class RunWriter {
 public:
  // Writes the file with no rows; throws std::runtime_error naming the file on failure, and
  // when the file exists unless options.overwrite.
  RunWriter(const std::filesystem::path& file, const RunInfo& info,
            std::vector<SeriesSpec> series, RunWriterOptions options = {});
  // Reopens the run file of an interrupted run at its checkpoint: the rows up to the
  // checkpoint's series_rows, the summary and the checkpoint are kept, later rows dropped. The
  // file on disk is left as it is until the next flush or commit. Throws std::runtime_error
  // when the file has no checkpoint, is complete, or its series differ from `series`.
  struct ResumeAtCheckpoint {};
  RunWriter(const std::filesystem::path& file, const RunInfo& info, std::vector<SeriesSpec> series,
            ResumeAtCheckpoint);
  ~RunWriter();  // without close(): flushes, leaving complete = 0; errors are swallowed
  RunWriter(const RunWriter&) = delete;
  RunWriter& operator=(const RunWriter&) = delete;

  // One row: the time [s] and one value per series, in the order given at creation.
  // Times must not decrease. Throws std::invalid_argument on a wrong row, std::length_error
  // past max_series_rows.
  void append(double time_s, std::span<const double> values);

  void write_summary(const std::string& name, double value, const std::string& units,
                     const std::string& description);

  void flush();                        // rewrites the file with every row so far
  void commit(Checkpoint checkpoint);  // the same with a new checkpoint; sets its series_rows
  void close();                        // final flush with complete = 1

  std::uint64_t rows() const;  // appended so far
  // The values of series `name` ("t" for the times) appended so far; throws for an unknown name.
  const std::vector<double>& values(const std::string& name) const;
  const std::optional<Checkpoint>& checkpoint() const;  // of the last commit (or resumed)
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
  // Verifies the header's checksum, then the layout (root attributes, /series of equal-length
  // 1-D doubles with their labels, /summary of scalars); throws RunFileError naming the problem.
  explicit RunReader(const std::filesystem::path& file);
  ~RunReader();
  RunReader(const RunReader&) = delete;
  RunReader& operator=(const RunReader&) = delete;

  std::string text_attribute(const std::string& name) const;
  std::int64_t integer_attribute(const std::string& name) const;
  double real_attribute(const std::string& name) const;

  std::vector<std::string> series_names() const;  // "t" first, then in creation order
  SeriesData series(const std::string& name) const;
  std::vector<SummaryValue> summary() const;
  bool complete() const;                         // closed normally, not interrupted
  std::optional<Checkpoint> checkpoint() const;  // throws if the stored one is damaged

  const std::filesystem::path& path() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace suffusion
