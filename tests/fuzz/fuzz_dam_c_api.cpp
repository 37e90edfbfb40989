// Fuzz target: the dam model's C ABI (suffusion/dam.h) from the thesis dam of the tests with
// any of its fields overwritten (NaN, infinities, huge, negative, scaled, small integers for the
// counts and enums), then an arbitrary sequence of steps, forecasts and threshold searches.
// Every call returns a status; an accepted handle's outputs are finite; nothing crashes, traps
// on undefined behaviour, hangs or leaks.
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <initializer_list>

#include "../predictor/dam_test_params.hpp"
#include "fuzz_bytes.hpp"
#include "fuzz_dam_inputs.hpp"
#include "suffusion/dam.h"

namespace {

using fuzz::Bytes;
using fuzz::edit;
using fuzz::head;
using fuzz::span;

void require_finite(const suffusion_dam_output& o) {
  for (const double* values : {o.cell_fines_content, o.cell_porosity, o.cell_gradient, o.cell_volumetric_strain,
                               o.cell_shear_strain}) {
    fuzz::require_finite(values, SUFFUSION_DAM_MAX_CELLS);
  }
  for (const double* values : {o.settlement_m, o.horizontal_displacement_m, o.piezometer_head_m, o.fines_content}) {
    fuzz::require_finite(values, SUFFUSION_DAM_MAX_POINTS);
  }
  fuzz::require_finite({o.time_s, o.head_m, o.eroded_fraction, o.discharge_m2_s});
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
    const std::size_t length = head_path(in, now_s, settings.max_step_s, path);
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
