// Fuzz target: the predictor's C ABI with structs of arbitrary doubles (NaN, infinities,
// subnormals, huge values) and an arbitrary sequence of calls. Every call returns a status;
// an accepted handle's outputs are finite; nothing crashes, traps on undefined behaviour, or
// allocates after create.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <cstring>

#include "fuzz_bytes.hpp"
#include "suffusion/predictor.h"

namespace {

using fuzz::Bytes;
using fuzz::span;

// Overwrites some 8-byte words of a struct (a byte per group of eight says which, as a bit
// mask): its doubles, and the enum among them, so that inputs explore near the defaults as well
// as far from them.
template <class Struct>
void perturb(Bytes& in, Struct& s) {
  static_assert(sizeof(Struct) % 8 == 0);
  auto* bytes = reinterpret_cast<unsigned char*>(&s);
  const std::size_t words = sizeof(Struct) / 8;
  for (std::size_t k = 0; k < words; k += 8) {
    const auto mask = in.take<std::uint8_t>();
    for (std::size_t j = k; j < k + 8 && j < words; ++j) {
      if (mask & (1u << (j - k))) {
        const auto word = in.take<std::uint64_t>();
        std::memcpy(bytes + 8 * j, &word, 8);
      }
    }
  }
}

void require_finite(const suffusion_output& o) {
  const double values[] = {o.time_s,           o.hydraulic_gradient, o.mass_loss_ratio, o.void_ratio,
                           o.porosity,         o.fines_content,      o.permeability_m_s, o.seepage_velocity_m_s,
                           o.axial_strain,     o.volumetric_strain,  o.shear_strain,     o.peak_stress_ratio};
  for (const double v : values) {
    if (!std::isfinite(v)) std::abort();
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  Bytes in(data, size);
  suffusion_params params;
  suffusion_settings settings;
  suffusion_default_params(&params);
  suffusion_default_settings(&settings);
  perturb(in, params);
  perturb(in, settings);
  suffusion_predictor* predictor = nullptr;
  char message[256];
  if (suffusion_create(&params, &settings, &predictor, message, sizeof message) != SUFFUSION_OK) {
    if (predictor != nullptr || std::memchr(message, '\0', sizeof message) == nullptr) std::abort();
    return 0;
  }
  suffusion_output output;
  suffusion_output outputs[16];
  suffusion_reading path[4];
  double now_s = 0.0;  // the handle's time
  for (int call = 0; call < 32 && !in.empty(); ++call) {
    const auto which = in.take<std::uint8_t>() % 4;
    if (which == 0) {
      const suffusion_reading r{now_s + span(in, settings.max_step_s), in.take<double>(), in.take<double>(),
                                in.take<double>()};
      if (suffusion_step(predictor, &r, &output) == SUFFUSION_OK) {
        require_finite(output);
        now_s = r.time_s;
      }
    } else if (which == 1) {
      const suffusion_flux_reading r{now_s + span(in, settings.max_step_s), in.take<double>(), in.take<double>(),
                                     in.take<double>()};
      if (suffusion_step_flux(predictor, &r, &output) == SUFFUSION_OK) {
        require_finite(output);
        now_s = r.time_s;
      }
    } else {
      const std::size_t length = in.take<std::uint8_t>() % 5;
      double path_s = now_s;
      for (std::size_t k = 0; k < length; ++k) {
        path_s += span(in, settings.max_step_s);
        path[k] = {path_s, in.take<double>(), in.take<double>(), in.take<double>()};
      }
      const double horizon = span(in, settings.max_step_s), second = in.take<double>();
      if (which == 2) {
        std::size_t written = 0;
        const auto status = suffusion_forecast(predictor, path, length, horizon, second, outputs, 16, &written);
        if (written > 16) std::abort();
        if (status == SUFFUSION_OK) {
          for (std::size_t k = 0; k < written; ++k) require_finite(outputs[k]);
        }
      } else {
        double time_s = 0.0;
        suffusion_time_to_threshold(predictor, path, length, horizon, second, &time_s);
      }
    }
  }
  suffusion_destroy(predictor);
  return 0;
}
