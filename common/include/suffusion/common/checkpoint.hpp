// Restart checkpoints, committed atomically.
//
// A checkpoint is written as a complete HDF5 file beside the run file (RUN.checkpoint.h5):
// first to RUN.checkpoint.h5.tmp, flushed to disk (fsync), then renamed over the previous
// one. rename() is atomic on POSIX file systems, so a process killed at any moment leaves
// either the previous checkpoint or the new one, never a mixture. The run file reaches it
// through the external link /checkpoint. A checksum over the whole state is stored with it
// and verified on reading.
#pragma once

#include <cstdint>
#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <vector>

namespace suffusion {

struct Checkpoint {
  std::int64_t step = 0;
  double time_s = 0.0;
  std::uint64_t series_rows = 0;  // rows of /series committed with this checkpoint
  std::map<std::string, std::vector<double>> reals;
  std::map<std::string, std::vector<std::int64_t>> integers;

  bool operator==(const Checkpoint&) const = default;
};

// FNV-1a 64 over every field, names and raw bytes included.
std::uint64_t checksum(const Checkpoint& checkpoint);

// Writes `checkpoint` to `file` atomically (see above). Throws std::runtime_error on I/O errors.
void write_checkpoint(const std::filesystem::path& file, const Checkpoint& checkpoint);

// The checkpoint in `file`, or nullopt when there is none. Throws std::runtime_error when the
// file exists but is not a complete checkpoint (wrong format or checksum mismatch).
std::optional<Checkpoint> read_checkpoint(const std::filesystem::path& file);

// RUN.h5 -> RUN.checkpoint.h5
std::filesystem::path checkpoint_path_for(const std::filesystem::path& run_file);

}  // namespace suffusion
