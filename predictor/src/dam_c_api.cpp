// The C ABI of the dam model (suffusion/dam.h) over DamModel. Only suffusion_dam_create
// allocates; no exception crosses the boundary. Readings, outputs and settings have the C++
// structs' layout (dam_c_conversions.cpp), so paths and forecast buffers pass through uncopied.
#include "suffusion/dam.h"

#include <cmath>
#include <new>

#include "dam_c_conversions.hpp"

struct suffusion_dam {
  suffusion::DamModel model;
};

extern "C" {

void suffusion_dam_default_settings(suffusion_dam_settings* settings) {
  if (settings == nullptr) return;
  const suffusion::DamSettings defaults;
  settings->max_step_s = defaults.max_step_s;
  settings->calibrated_head_min_m = defaults.calibrated_head_min_m;
  settings->calibrated_head_max_m = defaults.calibrated_head_max_m;
  settings->max_erosion_per_step = defaults.max_erosion_per_step;
}

suffusion_status suffusion_dam_create(const suffusion_dam_params* params, const suffusion_dam_settings* settings,
                                      suffusion_dam** dam, char* message, size_t message_size) {
  using namespace suffusion;
  if (message != nullptr && message_size > 0) message[0] = '\0';
  if (params == nullptr || dam == nullptr) return SUFFUSION_ERROR_NULL_ARGUMENT;
  *dam = nullptr;
  const DamModelParams p = dam_c::to_cpp(*params);
  const DamSettings s = dam_c::to_cpp(settings);
  if (const ParameterCheck problem = dam_c::check_c(*params, p, s)) {
    if (message != nullptr && message_size > 0) format_problem(*problem, message, message_size);
    return SUFFUSION_ERROR_INVALID_PARAMETER;
  }
  *dam = new (std::nothrow) suffusion_dam{DamModel(p, s)};
  return *dam != nullptr ? SUFFUSION_OK : SUFFUSION_ERROR_OUT_OF_MEMORY;
}

void suffusion_dam_destroy(suffusion_dam* dam) { delete dam; }

suffusion_status suffusion_dam_step(suffusion_dam* dam, const suffusion_dam_reading* reading,
                                    suffusion_dam_output* output) {
  if (dam == nullptr || reading == nullptr || output == nullptr) return SUFFUSION_ERROR_NULL_ARGUMENT;
  return dam->model.step(*suffusion::dam_c::as_cpp(reading), *suffusion::dam_c::as_cpp(output));
}

suffusion_status suffusion_dam_forecast(const suffusion_dam* dam, const suffusion_dam_reading* path,
                                        size_t path_length, double horizon_s, double output_interval_s,
                                        suffusion_dam_output* outputs, size_t capacity, size_t* written) {
  if (dam == nullptr || outputs == nullptr || written == nullptr) return SUFFUSION_ERROR_NULL_ARGUMENT;
  return dam->model.forecast(suffusion::dam_c::as_cpp(path), path_length, horizon_s, output_interval_s,
                             suffusion::dam_c::as_cpp(outputs), capacity, written);
}

suffusion_status suffusion_dam_time_to_threshold(const suffusion_dam* dam, const suffusion_dam_reading* path,
                                                 size_t path_length, double horizon_s, int quantity, int point,
                                                 double threshold, double* time_s) {
  using Quantity = suffusion::DamModel::Quantity;
  if (dam == nullptr || time_s == nullptr) return SUFFUSION_ERROR_NULL_ARGUMENT;
  if (quantity < SUFFUSION_DAM_SETTLEMENT || quantity > SUFFUSION_DAM_ERODED_FRACTION) {
    *time_s = INFINITY;
    return SUFFUSION_ERROR_INVALID_PARAMETER;
  }
  static_assert(static_cast<int>(Quantity::settlement) == SUFFUSION_DAM_SETTLEMENT &&
                static_cast<int>(Quantity::fines_content) == SUFFUSION_DAM_FINES_CONTENT &&
                static_cast<int>(Quantity::eroded_fraction) == SUFFUSION_DAM_ERODED_FRACTION);
  return dam->model.time_to_threshold(suffusion::dam_c::as_cpp(path), path_length, horizon_s,
                                      static_cast<Quantity>(quantity), point, threshold, time_s);
}

size_t suffusion_dam_handle_size(void) { return sizeof(suffusion_dam); }

}  // extern "C"
