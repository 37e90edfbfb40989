#include "suffusion/monitor/dam_point.hpp"

#include <algorithm>
#include <cmath>

#include "suffusion/common/bad_input.hpp"
#include "suffusion/predictor/conventions.hpp"

namespace suffusion::monitor {

namespace {

constexpr double dormant_rate_per_day = 1e-4, accelerating_rate_per_day = 1e-3, accelerating_ratio = 1.5;
constexpr double regime_window_s = 7.0 * units::day;

int point_index(const std::vector<std::string>& names, const std::string& name, const std::string& what,
                const std::string& params_file) {
  const auto it = std::find(names.begin(), names.end(), name);
  if (it == names.end()) {
    std::string known;
    for (const std::string& n : names) known += (known.empty() ? "" : ", ") + n;
    throw BadInput(what + " names the point '" + name + "', which " + params_file + " lacks; accepted: " + known);
  }
  return static_cast<int>(it - names.begin());
}

}  // namespace

DamPoint::DamPoint(const MonitorConfig& config, const DamParamsFile& params)
    : config_(config), point_names_(params.point_names) {
  if (config.limits.size() > max_limits) {
    throw BadInput("the monitor has " + std::to_string(config.limits.size()) + " limits; accepted: at most " +
                   std::to_string(max_limits));
  }
  for (const SensorConfig& s : config.sensors) {
    sensor_point_.push_back(s.quantity == DamObserved::discharge
                                ? 0
                                : point_index(point_names_, s.point, "sensor " + s.field, config.params_file));
  }
  for (const LimitConfig& l : config.limits) {
    limit_point_.push_back(point_index(point_names_, l.point, "limit " + l.name, config.params_file));
  }
  if (const ParameterCheck problem = check(config.filter, params.model)) {
    throw BadInput(std::string("the filter is refused: ") + problem->parameter + " = " + std::to_string(problem->value));
  }
  filter_ = DamFilter::create(params.model, params.settings, config.filter);
  if (!filter_) throw std::runtime_error("the filter's members could not be allocated");
}

// E at time t, linear between the kept readings (the first before the window: held).
double DamPoint::eroded_at(double t) const {
  if (t <= history_t_[0]) return history_e_[0];
  for (int k = 1; k < history_count_; ++k) {
    if (t <= history_t_[k]) {
      const double w = (t - history_t_[k - 1]) / (history_t_[k] - history_t_[k - 1]);
      return history_e_[k - 1] + w * (history_e_[k] - history_e_[k - 1]);
    }
  }
  return history_e_[history_count_ - 1];
}

int DamPoint::regime_of(double time_s, double eroded_fraction) {
  // Keep two weeks of readings: drop the oldest while the second oldest is that old already.
  while (history_count_ > 1 && (history_count_ == static_cast<int>(history_t_.size()) ||
                                history_t_[1] <= time_s - 2.0 * regime_window_s)) {
    std::copy(history_t_.begin() + 1, history_t_.begin() + history_count_, history_t_.begin());
    std::copy(history_e_.begin() + 1, history_e_.begin() + history_count_, history_e_.begin());
    --history_count_;
  }
  history_t_[history_count_] = time_s;
  history_e_[history_count_] = eroded_fraction;
  ++history_count_;
  if (time_s - history_t_[0] < regime_window_s) return regime_;  // less than a week read: as it was
  const double week_ago = eroded_at(time_s - regime_window_s);
  const double rate = (eroded_fraction - week_ago) / regime_window_s * units::day;
  const double rate_before = time_s - history_t_[0] >= 2.0 * regime_window_s
                                 ? (week_ago - eroded_at(time_s - 2.0 * regime_window_s)) / regime_window_s * units::day
                                 : rate;
  // Hysteresis: a dormant dam wakes at twice the rate an eroding one falls asleep below, so that
  // a rate near the bound does not switch at every reading.
  const double dormant_below = regime_ == 0 ? 2.0 * dormant_rate_per_day : dormant_rate_per_day;
  regime_ = rate < dormant_below ? 0
            : rate >= accelerating_rate_per_day && rate >= accelerating_ratio * rate_before ? 2
                                                                                            : 1;
  return regime_;
}

suffusion_status DamPoint::take(double time_s, double head_m, const Reading& reading,
                                const std::array<bool, max_sensors>& excluded, DamAssessment& a) {
  std::array<DamObservation, ensemble_max_observations> observed;
  std::size_t count = 0;
  for (std::size_t k = 0; k < config_.sensors.size() && count < observed.size(); ++k) {
    if (reading.problem[k + 1] != ValueProblem::none || excluded[k + 1]) continue;
    const SensorConfig& s = config_.sensors[k];
    observed[count++] = {s.quantity, sensor_point_[k], reading.value_si[k + 1], s.noise_si};
  }
  const suffusion_status status = filter_->step({time_s, head_m}, observed.data(), count, a.output);
  if (status != SUFFUSION_OK) return status;
  a.observations = static_cast<int>(count);
  const DamReading held[] = {{time_s + config_.horizon_s, head_m}};
  for (std::size_t l = 0; l < config_.limits.size(); ++l) {
    const LimitConfig& limit = config_.limits[l];
    double median = INFINITY, q05 = INFINITY;
    const suffusion_status s = filter_->time_to_threshold(held, 1, config_.horizon_s, limit.quantity, limit_point_[l],
                                                         limit.limit_si, &median, &q05);
    a.median_s[l] = s == SUFFUSION_OK ? median - time_s : INFINITY;
    a.earliest_s[l] = s == SUFFUSION_OK ? q05 - time_s : INFINITY;
  }
  a.regime = regime_of(time_s, a.output.eroded_fraction.mean);
  return SUFFUSION_OK;
}

}  // namespace suffusion::monitor
