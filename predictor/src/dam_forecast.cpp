// The dam model's forecasts and time to a threshold: marches of a copy of the state along an
// assumed head path (dam_march.hpp).
#include <cmath>

#include "dam_march.hpp"
#include "suffusion/predictor/dam_model.hpp"

namespace suffusion {

bool DamModel::valid_path(const DamReading* path, std::size_t length) const {
  if (path == nullptr || length == 0) return false;
  double previous = state_.time_s;
  for (std::size_t k = 0; k < length; ++k) {
    if (!dam_detail::valid_reading(path[k]) || !(path[k].time_s > previous)) return false;
    previous = path[k].time_s;
  }
  return true;
}

namespace {

// The rows of a forecast from `model`'s state: write_row(k, state) for each, the first the
// current state; the statuses of DamModel::forecast.
template <class March, class WriteRow>
suffusion_status forecast_rows(double now_s, double horizon_s, double interval_s, std::size_t capacity,
                               std::size_t* written, March march, WriteRow write_row) {
  // Compared as a double first: horizon / interval may be beyond any size_t (a tiny interval).
  const double rows_needed = std::floor(horizon_s / interval_s + 1e-9) + 1.0;
  if (!(rows_needed <= static_cast<double>(capacity))) return SUFFUSION_ERROR_BUFFER_TOO_SMALL;
  const auto rows = static_cast<std::size_t>(rows_needed);
  write_row(0);
  for (std::size_t k = 1; k < rows; ++k) {
    if (!march(now_s + static_cast<double>(k) * interval_s)) return SUFFUSION_ERROR_TOO_MANY_STEPS;  // *written stays 0
    write_row(k);
  }
  *written = rows;
  return SUFFUSION_OK;
}

}  // namespace

template <class WriteRow>
suffusion_status DamModel::forecast_with(const DamReading* path, std::size_t length, double horizon_s,
                                         double interval_s, std::size_t capacity, std::size_t* written,
                                         WriteRow write_row) const {
  if (written == nullptr) return SUFFUSION_ERROR_NULL_ARGUMENT;
  *written = 0;
  if (!valid_path(path, length) || !(horizon_s >= 0.0) || !std::isfinite(horizon_s) || !(interval_s > 0.0)) {
    return SUFFUSION_ERROR_INVALID_PATH;
  }
  State s = state_;
  std::size_t next = 0;
  long steps_left = SUFFUSION_MAX_STEPS_PER_CALL;
  return forecast_rows(
      state_.time_s, horizon_s, interval_s, capacity, written,
      [&](double target) {
        return march(s, target, path, length, next, steps_left, [](const State&) { return true; }) !=
               MarchEnd::out_of_steps;
      },
      [&](std::size_t k) { write_row(k, s); });
}

suffusion_status DamModel::forecast(const DamReading* path, std::size_t length, double horizon_s, double interval_s,
                                    DamOutput* outputs, std::size_t capacity, std::size_t* written) const {
  if (outputs == nullptr) return SUFFUSION_ERROR_NULL_ARGUMENT;
  return forecast_with(path, length, horizon_s, interval_s, capacity, written,
                       [&](std::size_t k, const State& s) { outputs[k] = output_of(s); });
}

suffusion_status DamModel::forecast_quantity(const DamReading* path, std::size_t length, double horizon_s,
                                             double interval_s, Quantity quantity_kind, int point, double* values,
                                             std::size_t capacity, std::size_t* written) const {
  if (values == nullptr) return SUFFUSION_ERROR_NULL_ARGUMENT;
  if (quantity_kind != Quantity::eroded_fraction && !(point >= 0 && point < params_.point_count)) {
    if (written != nullptr) *written = 0;
    return SUFFUSION_ERROR_INVALID_PARAMETER;
  }
  return forecast_with(path, length, horizon_s, interval_s, capacity, written,
                       [&](std::size_t k, const State& s) { values[k] = quantity(s, quantity_kind, point); });
}

suffusion_status DamModel::time_to_threshold(const DamReading* path, std::size_t length, double horizon_s,
                                             Quantity quantity_kind, int point, double threshold,
                                             double* time_s) const {
  if (time_s == nullptr) return SUFFUSION_ERROR_NULL_ARGUMENT;
  *time_s = INFINITY;
  const bool at_point = quantity_kind != Quantity::eroded_fraction;
  if (at_point && !(point >= 0 && point < params_.point_count)) return SUFFUSION_ERROR_INVALID_PARAMETER;
  if (!valid_path(path, length) || !(horizon_s >= 0.0) || !std::isfinite(horizon_s) || !std::isfinite(threshold)) {
    return SUFFUSION_ERROR_INVALID_PATH;
  }
  // Fines content falls to its threshold; settlement and the eroded fraction rise to theirs.
  const double sign = quantity_kind == Quantity::fines_content ? -1.0 : 1.0;
  const double target = sign * threshold;
  double before = sign * quantity(state_, quantity_kind, point);
  if (before >= target) {
    *time_s = state_.time_s;
    return SUFFUSION_OK;
  }
  State s = state_;
  double t_before = s.time_s;
  std::size_t next = 0;
  long steps_left = SUFFUSION_MAX_STEPS_PER_CALL;
  const MarchEnd end =
      march(s, state_.time_s + horizon_s, path, length, next, steps_left, [&](const State& after) {
        const double value = sign * quantity(after, quantity_kind, point);
        if (value < target) {
          before = value;
          t_before = after.time_s;
          return true;
        }
        *time_s = t_before + (after.time_s - t_before) * (target - before) / (value - before);
        return false;
      });
  return end == MarchEnd::out_of_steps ? SUFFUSION_ERROR_TOO_MANY_STEPS : SUFFUSION_OK;
}

}  // namespace suffusion
