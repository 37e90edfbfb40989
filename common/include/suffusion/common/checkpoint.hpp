// Restart state of a run, stored as the /checkpoint group of its run file (run_file.hpp),
// with a checksum over the whole state that the reader verifies.
#pragma once

#include <cstdint>
#include <map>
#include <string>
#include <vector>

namespace suffusion {

struct Checkpoint {
  std::int64_t step = 0;
  double time_s = 0.0;
  std::uint64_t series_rows = 0;  // rows of /series that belong to this state
  std::map<std::string, std::vector<double>> reals;
  std::map<std::string, std::vector<std::int64_t>> integers;

  bool operator==(const Checkpoint&) const = default;
};

// FNV-1a 64 over every field, names and raw bytes included.
std::uint64_t checksum(const Checkpoint& checkpoint);

}  // namespace suffusion
