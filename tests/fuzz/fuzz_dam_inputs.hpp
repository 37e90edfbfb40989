// What the dam model's fuzz targets share (fuzz_dam_c_api.cpp, fuzz_dam_filter_c_api.cpp): the
// edits of a C struct's words, a head and a head path from the input, and the abort on a
// non-finite output.
#pragma once

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <initializer_list>
#include <iterator>

#include "fuzz_bytes.hpp"
#include "suffusion/dam.h"

namespace fuzz {

// Values that sit on the edges of the checks.
inline constexpr double special_values[] = {NAN, INFINITY, -INFINITY, 0.0,    -0.0,    -1.0,
                                            1.0, 1e308,    -1e308,    5e-324, 1e-300, 1e300};

inline double special_value(Bytes& in) { return special_values[in.take<std::uint8_t>() % std::size(special_values)]; }

// Up to `most` edits of a struct's 8-byte words, each at a word the input names: a raw word, a
// special value, a small integer in its first four bytes (the counts, the law, a point's cell),
// or the word's double scaled by a power of two (near the valid values).
template <class Struct>
void edit(Bytes& in, Struct& s, unsigned most) {
  static_assert(sizeof(Struct) % 8 == 0);
  auto* bytes = reinterpret_cast<unsigned char*>(&s);
  constexpr std::size_t words = sizeof(Struct) / 8;
  const unsigned edits = in.take<std::uint8_t>() % (most + 1);
  for (unsigned k = 0; k < edits; ++k) {
    unsigned char* word = bytes + 8 * (in.take<std::uint16_t>() % words);
    const auto kind = in.take<std::uint8_t>() % 4;
    if (kind == 0) {
      const auto raw = in.take<std::uint64_t>();
      std::memcpy(word, &raw, 8);
    } else if (kind == 1) {
      const double special = special_value(in);
      std::memcpy(word, &special, 8);
    } else if (kind == 2) {
      const std::int32_t small = in.take<std::int8_t>();
      std::memcpy(word, &small, 4);
    } else {
      double value;
      std::memcpy(&value, word, 8);
      value = std::ldexp(value, in.take<std::int8_t>());
      std::memcpy(word, &value, 8);
    }
  }
}

// A head from the input: non-finite as it is, else folded into (-1200, 1200) m, so that the
// valid range [0, 1000] and both sides of it are common.
inline double head(Bytes& in) {
  const double x = in.take<double>();
  return std::isfinite(x) ? std::fmod(x, 1200.0) : x;
}

// A head path of 0 to 4 readings after now_s, each a fuzzed span after the one before; its length.
inline std::size_t head_path(Bytes& in, double now_s, double max_step_s, suffusion_dam_reading (&path)[4]) {
  const std::size_t length = in.take<std::uint8_t>() % 5;
  double path_s = now_s;
  for (std::size_t k = 0; k < length; ++k) {
    path_s += span(in, max_step_s);
    path[k] = {path_s, head(in)};
  }
  return length;
}

inline void require_finite(double value) {
  if (!std::isfinite(value)) std::abort();
}

inline void require_finite(const double* values, std::size_t count) {
  for (std::size_t k = 0; k < count; ++k) require_finite(values[k]);
}

inline void require_finite(std::initializer_list<double> values) {
  for (const double v : values) require_finite(v);
}

}  // namespace fuzz
