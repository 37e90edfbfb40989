// Fuzz target: the dam model's C ABI (suffusion/dam.h) from the thesis dam of the tests with
// any of its fields overwritten (NaN, infinities, huge, negative, scaled, small integers for the
// counts and enums), then an arbitrary sequence of steps, forecasts and threshold searches.
// Every call returns a status; an accepted handle's outputs are finite; nothing crashes, traps
// on undefined behaviour, hangs or leaks.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <iterator>

#include "../predictor/dam_test_params.hpp"
#include "fuzz_bytes.hpp"
#include "suffusion/dam.h"

namespace {

using fuzz::Bytes;
using fuzz::span;

// Values that sit on the edges of the checks.
constexpr double special_values[] = {NAN, INFINITY, -INFINITY, 0.0,    -0.0,    -1.0,
                                      1.0, 1e308,    -1e308,    5e-324, 1e-300, 1e300};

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
      std::memcpy(word, &special_values[in.take<std::uint8_t>() % std::size(special_values)], 8);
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
double head(Bytes& in) {
  const double x = in.take<double>();
  return std::isfinite(x) ? std::fmod(x, 1200.0) : x;
}

void require_finite(const suffusion_dam_output& o) {
  const double* arrays[] = {o.cell_fines_content, o.cell_porosity, o.cell_gradient, o.cell_volumetric_strain,
                            o.cell_shear_strain};
  for (const double* values : arrays) {
    for (int i = 0; i < SUFFUSION_DAM_MAX_CELLS; ++i) {
      if (!std::isfinite(values[i])) std::abort();
    }
  }
  const double* point_arrays[] = {o.settlement_m, o.horizontal_displacement_m, o.piezometer_head_m, o.fines_content};
  for (const double* values : point_arrays) {
    for (int j = 0; j < SUFFUSION_DAM_MAX_POINTS; ++j) {
      if (!std::isfinite(values[j])) std::abort();
    }
  }
  const double scalars[] = {o.time_s, o.head_m, o.eroded_fraction, o.discharge_m2_s};
  for (const double v : scalars) {
    if (!std::isfinite(v)) std::abort();
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  Bytes in(data, size);
  suffusion_dam_params params = dam_test::to_c(dam_test::thesis_dam(1 + in.take<std::uint8_t>() % 16));
  suffusion_dam_settings settings;
  suffusion_dam_default_settings(&settings);
  edit(in, params, 31);
  edit(in, settings, 3);
  suffusion_dam* dam = nullptr;
  char message[256];
  if (suffusion_dam_create(&params, &settings, &dam, message, sizeof message) != SUFFUSION_OK) {
    if (dam != nullptr || std::memchr(message, '\0', sizeof message) == nullptr) std::abort();
    return 0;
  }
  suffusion_dam_output output;
  suffusion_dam_output outputs[16];
  suffusion_dam_reading path[4];
  double now_s = 0.0;  // the handle's time
  for (int call = 0; call < 32 && !in.empty(); ++call) {
    const auto which = in.take<std::uint8_t>() % 3;
    if (which == 0) {
      const suffusion_dam_reading r{now_s + span(in, settings.max_step_s), head(in)};
      if (suffusion_dam_step(dam, &r, &output) == SUFFUSION_OK) {
        require_finite(output);
        now_s = r.time_s;
      }
      continue;
    }
    const std::size_t length = in.take<std::uint8_t>() % 5;
    double path_s = now_s;
    for (std::size_t k = 0; k < length; ++k) {
      path_s += span(in, settings.max_step_s);
      path[k] = {path_s, head(in)};
    }
    const double horizon_s = span(in, settings.max_step_s);
    if (which == 1) {
      std::size_t written = 99;
      const double interval_s = span(in, settings.max_step_s);
      const auto status = suffusion_dam_forecast(dam, path, length, horizon_s, interval_s, outputs, 16, &written);
      if (status != SUFFUSION_OK ? written != 0 : written == 0 || written > 16) std::abort();
      for (std::size_t k = 0; k < written; ++k) require_finite(outputs[k]);
    } else {
      const int quantity = in.take<std::int8_t>() % 4, point = in.take<std::int8_t>() % 10;
      double time_s = 0.0;
      const auto status = suffusion_dam_time_to_threshold(dam, path, length, horizon_s, quantity, point,
                                                          in.take<double>(), &time_s);
      if (status == SUFFUSION_OK && !(time_s >= now_s)) std::abort();  // a time from now on, or INFINITY
    }
  }
  suffusion_dam_destroy(dam);
  return 0;
}
