// The checkpoint of step k used by the crash test: its content is a pure function of k, so
// the test can rebuild exactly what the killed writer committed and compare bit for bit.
// series_rows is what RunWriter::commit sets it to in the crash writer.
#pragma once

#include <cstdint>
#include <cstring>

#include "suffusion/common/checkpoint.hpp"

namespace suffusion::testing {

inline constexpr int rows_per_commit = 100;  // series rows the crash writer adds per commit

inline Checkpoint deterministic_checkpoint(std::int64_t step) {
  std::uint64_t state = 0x9E3779B97F4A7C15ull * static_cast<std::uint64_t>(step + 1);
  auto next = [&state] {  // splitmix64
    state += 0x9E3779B97F4A7C15ull;
    std::uint64_t z = state;
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
    return z ^ (z >> 31);
  };
  Checkpoint c;
  c.step = step;
  c.time_s = 0.125 * static_cast<double>(step);
  c.series_rows = static_cast<std::uint64_t>(step + 1) * rows_per_commit;  // as committed
  // Sizes vary with the step so that files differ in layout, not only in values.
  const std::size_t n = 2000 + static_cast<std::size_t>(next() % 20000);
  std::vector<double> positions(n);
  for (double& x : positions) {
    const std::uint64_t bits = (next() >> 12) | 0x3FF0000000000000ull;  // a double in [1, 2)
    std::memcpy(&x, &bits, sizeof x);
  }
  std::vector<std::int64_t> ids(n / 4);
  for (auto& id : ids) id = static_cast<std::int64_t>(next());
  c.reals["positions"] = std::move(positions);
  c.reals["empty"] = {};
  c.integers["ids"] = std::move(ids);
  return c;
}

}  // namespace suffusion::testing
