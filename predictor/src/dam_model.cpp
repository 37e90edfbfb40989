// The dam model's state and its sub-step (dam_model.hpp has the equations), and stepping.
#include "suffusion/predictor/dam_model.hpp"

#include <cmath>
#include <cstring>

#include "dam_march.hpp"

namespace suffusion {

namespace {

// e of a porosity.
double void_ratio_of(double porosity) { return porosity / (1.0 - porosity); }

// The same bits (a parameter unchanged, not merely equal: -0 and 0 differ here).
bool same_bits(double a, double b) { return std::memcmp(&a, &b, sizeof(double)) == 0; }

// The same bits in every field of a struct of `doubles` doubles (its size asserts that it has no
// other field and no padding).
template <std::size_t doubles, class T>
bool same_bits(const T& a, const T& b) {
  static_assert(sizeof(T) == doubles * sizeof(double));
  return std::memcmp(&a, &b, sizeof(T)) == 0;
}

// Whether the cells' factors at their held stresses (CellConstants::erosion, ::soil) of `a`
// are those of `b`: the same erosion and critical-state parameters and the same stresses.
bool same_stress_factors(const DamModelParams& a, const DamModelParams& b) {
  if (a.cell_count != b.cell_count || a.soil.suffusion_strains != b.soil.suffusion_strains ||
      !same_bits<5>(a.soil.erosion, b.soil.erosion) || !same_bits<17>(a.soil.critical_state, b.soil.critical_state)) {
    return false;
  }
  for (int i = 0; i < a.cell_count; ++i) {
    if (!same_bits(a.cells[i].mean_stress_Pa, b.cells[i].mean_stress_Pa) ||
        !same_bits(a.cells[i].deviatoric_stress_Pa, b.cells[i].deviatoric_stress_Pa)) {
      return false;
    }
  }
  return true;
}

}  // namespace

// x1 + (x_lag0 - x0) E - (x1 - x0) (1 - E)/x, E = exp(-x), x = dt/tau; tau = 0: x1. The ramp
// (1 - E)/x takes 1 - E as expm1, so that it stays exact for dt << tau, and divides by x rather
// than multiplying by tau/dt, which overflows for a reading a subnormal time after the last (its
// limit at x = 0 is 1).
LagStep LagStep::of(double tau_s, double dt_s) {
  if (!(tau_s > 0.0)) return {0.0, 0.0};
  const double x = dt_s / tau_s;
  return {std::exp(-x), x > 0.0 ? -std::expm1(-x) / x : 1.0};
}

double LagStep::operator()(double lagged, double x0, double x1) const {
  return x1 + (lagged - x0) * decay - (x1 - x0) * ramp;
}

DamModel::DamModel(const DamModelParams& params, const DamSettings& settings)
    : params_(params), settings_(settings), cell_constants_{}, state_{0.0, params.initial_head_m, 0.0, 0.0, {}, {}} {
  derive_constants(true);
  const DamSoilParams& soil = params_.soil;
  const double e_0 = void_ratio_of(soil.initial_porosity);
  for (int i = 0; i < params_.cell_count; ++i) {
    CellState& c = state_.cells[i];
    c.fines_content = soil.initial_fines_content;
    c.porosity = soil.initial_porosity;
    if (soil.suffusion_strains) c.strain_terms = constant_stress_terms(cell_constants_[i].soil, e_0, soil.initial_fines_content);
  }
  derive_permeabilities(state_);
}

void DamModel::derive_constants(bool stress_factors) {
  const DamSoilParams& soil = params_.soil;
  stable_solid_ = (1.0 - soil.initial_porosity) * (1.0 - soil.initial_fines_content);
  initial_fines_volume_ = (1.0 - soil.initial_porosity) * soil.initial_fines_content;
  decay_per_rate_ = params_.erosion_scale * soil.initial_fines_content / stable_solid_;
  free_share_ = 1.0;
  const double k_0 = soil.permeability.initial_m_s;
  for (int i = 0; i < params_.cell_count; ++i) {
    const DamCellParams& cell = params_.cells[i];
    free_share_ -= cell.resistance_share;
    CellConstants& constants = cell_constants_[i];
    constants.velocity_per_unit_head = cell.gradient_per_head * k_0;
    constants.resistance_per_unit_k = cell.resistance_share * k_0;
    if (!stress_factors) continue;
    constants.erosion = at_stress(soil.erosion, cell.mean_stress_Pa);
    if (soil.suffusion_strains) {
      constants.soil = constant_stress_at(soil.critical_state, cell.mean_stress_Pa, cell.deviatoric_stress_Pa);
    }
  }
}

void DamModel::derive_permeabilities(State& s) const {
  for (int i = 0; i < params_.cell_count; ++i) {
    CellState& c = s.cells[i];
    c.permeability_m_s = permeability_at(c.porosity, c.fines_content);
  }
  s.resistance = resistance(s);
}

// The filter's multipliers (erosion_scale, k_0, the points' weights) leave the cells' factors
// at their stresses and the lags' tau as they were: those are kept rather than recomputed (the
// same bits either way).
void DamModel::retune(const DamModelParams& params) {
  const bool same_lags =
      same_bits(params.head_lag_s, params_.head_lag_s) && same_bits(params.strain_lag_s, params_.strain_lag_s);
  const bool stress_factors = !same_stress_factors(params, params_);
  params_ = params;
  derive_constants(stress_factors);
  derive_permeabilities(state_);
  if (!same_lags) state_.lags.step_s = 0.0;  // the lags' filters are of the old tau
}

void DamModel::set_cell_fines_content(int cell, double fines_content) {
  const DamSoilParams& soil = params_.soil;
  const double f_rhs = soil.erosion.residual_fines_content, f_c0 = soil.initial_fines_content;
  CellState& c = state_.cells[cell];
  const double before = c.fines_content;
  c.fines_content = fines_content > f_c0 ? f_c0 : (fines_content < f_rhs ? f_rhs : fines_content);
  c.porosity = porosity_at(c.fines_content);
  if (soil.suffusion_strains && c.fines_content != before) strain(c, cell);
  // The other cells' k are those of their phi and f_c already.
  c.permeability_m_s = permeability_at(c.porosity, c.fines_content);
  state_.resistance = resistance(state_);
}

double DamModel::resistance(const State& s) const {
  double r = free_share_;
  for (int i = 0; i < params_.cell_count; ++i) {
    r += cell_constants_[i].resistance_per_unit_k / s.cells[i].permeability_m_s;
  }
  return r;
}

// The stable solid, Eq 7.8.
double DamModel::porosity_at(double fines_content) const { return 1.0 - stable_solid_ / (1.0 - fines_content); }

double DamModel::permeability_at(double porosity, double fines_content) const {
  const DamSoilParams& soil = params_.soil;
  return permeability(soil.permeability, porosity, fines_content, soil.initial_porosity, soil.initial_fines_content);
}

double DamModel::gradient(int i, double permeability_m_s, double head_m, double resistance_share_sum) const {
  return params_.cells[i].gradient_per_head * head_m * (params_.soil.permeability.initial_m_s / permeability_m_s) /
         resistance_share_sum;
}

// beta of d(f_c - f_rhs)/dt = -beta (f_c - f_rhs): n_hat (1 - f_c)^2 / A per unit of f_c - f_rhs,
// n_hat being linear in it (0 where nothing is left to erode). The flux v_i = k_i i_i does not
// depend on the cell's own k_i: a_i k_0 h / R.
double DamModel::decay_rate(int i, double fines_content, double head_per_resistance) const {
  if (!(fines_content > params_.soil.erosion.residual_fines_content)) return 0.0;
  const CellConstants& constants = cell_constants_[i];
  const double solid = 1.0 - fines_content;
  return decay_per_rate_ * rate_constant(constants.erosion, constants.velocity_per_unit_head * head_per_resistance) *
         solid * solid;
}

double DamModel::decay_rates(const State& s, CellRates& beta) const {
  const double per_resistance = s.head_m / s.resistance;
  const double f_rhs = params_.soil.erosion.residual_fines_content;
  double fastest = 0.0;
  for (int i = 0; i < params_.cell_count; ++i) {
    beta[i] = decay_rate(i, s.cells[i].fines_content, per_resistance);
    const double rate = beta[i] * (s.cells[i].fines_content - f_rhs);
    fastest = rate > fastest ? rate : fastest;
  }
  const double erodible = params_.soil.initial_fines_content - f_rhs;
  return erodible > 0.0 ? fastest / erodible : 0.0;  // f_c0 <= f_rhs: nothing ever erodes
}

// The predictor-corrector of the erosion: beta at the start gives the half-step state, beta
// there (at the midpoint head) the step from the start. Of the half-step state only f_c and R
// enter beta, so only they are kept; a cell with nothing left to erode keeps its k.
void DamModel::erode(State& s, double dt, double h_mid, const CellRates& beta_start) const {
  const double f_rhs = params_.soil.erosion.residual_fines_content;
  std::array<double, dam_max_cells> half_fines;
  double r_half = free_share_;
  for (int i = 0; i < params_.cell_count; ++i) {
    const CellState& c = s.cells[i];
    const double beta = beta_start[i];
    half_fines[i] = beta > 0.0 ? f_rhs + (c.fines_content - f_rhs) * std::exp(-0.5 * beta * dt) : c.fines_content;
    const double k = beta > 0.0 ? permeability_at(porosity_at(half_fines[i]), half_fines[i]) : c.permeability_m_s;
    r_half += cell_constants_[i].resistance_per_unit_k / k;
  }
  const double mid_per_resistance = h_mid / r_half;
  double r_end = free_share_;
  for (int i = 0; i < params_.cell_count; ++i) {
    const double beta = decay_rate(i, half_fines[i], mid_per_resistance);
    CellState& c = s.cells[i];
    if (beta > 0.0) {
      c.fines_content = f_rhs + (c.fines_content - f_rhs) * std::exp(-beta * dt);
      c.porosity = porosity_at(c.fines_content);
      c.permeability_m_s = permeability_at(c.porosity, c.fines_content);
    }
    r_end += cell_constants_[i].resistance_per_unit_k / c.permeability_m_s;
  }
  s.resistance = r_end;
}

// The strains of the cell's erosion since its terms were taken (Eqs 6.41-6.43); an infinite
// increment fails it.
void DamModel::strain(CellState& c, int i) const {
  if (c.failed) return;
  const ConstantStressAtStress& soil = cell_constants_[i].soil;
  const ConstantStressTerms after = constant_stress_terms(soil, void_ratio_of(c.porosity), c.fines_content);
  const StrainIncrement d = constant_stress_strain_increment(soil.at, c.strain_terms, after);
  if (!std::isfinite(d.volumetric) || !std::isfinite(d.shear)) {
    c.failed = true;
    return;
  }
  c.volumetric_strain += d.volumetric;
  c.shear_strain += d.shear;
  c.strain_terms = after;
}

void DamModel::substep(State& s, double t_end, double h_end, const CellRates& beta_start) const {
  const double dt = t_end - s.time_s, h_start = s.head_m;
  std::array<double, dam_max_cells> fines_before;
  for (int i = 0; i < params_.cell_count; ++i) fines_before[i] = s.cells[i].fines_content;
  erode(s, dt, 0.5 * (h_start + h_end), beta_start);
  if (s.lags.step_s != dt) s.lags = {dt, LagStep::of(params_.head_lag_s, dt), LagStep::of(params_.strain_lag_s, dt)};
  const LagStep& strain_lag = s.lags.strain;
  for (int i = 0; i < params_.cell_count; ++i) {
    CellState& c = s.cells[i];
    const double volumetric_before = c.volumetric_strain, shear_before = c.shear_strain;
    // An unchanged f_c (and so e) has a zero increment: a cell with nothing left to erode skips it.
    if (params_.soil.suffusion_strains && c.fines_content != fines_before[i]) strain(c, i);
    c.lagged_volumetric_strain = strain_lag(c.lagged_volumetric_strain, volumetric_before, c.volumetric_strain);
    c.lagged_shear_strain = strain_lag(c.lagged_shear_strain, shear_before, c.shear_strain);
  }
  s.lagged_head_m = s.lags.head(s.lagged_head_m, h_start, h_end);
  s.time_s = t_end;
  s.head_m = h_end;
}

double DamModel::watched(const State& s, double per_head, const std::array<double, dam_max_cells>& per_volumetric,
                         const std::array<double, dam_max_cells>& per_shear) const {
  double x = per_head * s.lagged_head_m;
  for (int i = 0; i < params_.cell_count; ++i) {
    x += per_volumetric[i] * s.cells[i].lagged_volumetric_strain + per_shear[i] * s.cells[i].lagged_shear_strain;
  }
  return x;
}

// (1 - phi) f_c is the fines' volume fraction (the erodible solid).
double DamModel::eroded_fraction(const State& s) const {
  double detached_m2 = 0.0;
  for (int i = 0; i < params_.cell_count; ++i) {
    const CellState& c = s.cells[i];
    detached_m2 += params_.cells[i].area_m2 * (initial_fines_volume_ - (1.0 - c.porosity) * c.fines_content);
  }
  return detached_m2 / params_.total_fines_m2;
}

double DamModel::quantity(const State& s, Quantity q, int j) const {
  if (q == Quantity::eroded_fraction) return eroded_fraction(s);
  const DamPointParams& point = params_.points[j];
  if (q == Quantity::settlement) {
    return watched(s, point.settlement_per_head, point.settlement_per_volumetric_strain,
                   point.settlement_per_shear_strain);
  }
  return point.fines_cell < 0 ? params_.soil.initial_fines_content : s.cells[point.fines_cell].fines_content;
}

DamOutput DamModel::output_of(const State& s) const {
  DamOutput o{};
  o.time_s = s.time_s;
  o.head_m = s.head_m;
  const double r = s.resistance;
  bool failed = false;
  for (int i = 0; i < params_.cell_count; ++i) {
    const CellState& c = s.cells[i];
    o.cell_fines_content[i] = c.fines_content;
    o.cell_porosity[i] = c.porosity;
    o.cell_gradient[i] = gradient(i, c.permeability_m_s, s.head_m, r);
    o.cell_volumetric_strain[i] = c.volumetric_strain;
    o.cell_shear_strain[i] = c.shear_strain;
    failed = failed || c.failed;
  }
  for (int j = 0; j < params_.point_count; ++j) {
    const DamPointParams& point = params_.points[j];
    o.settlement_m[j] = quantity(s, Quantity::settlement, j);
    o.horizontal_displacement_m[j] = watched(s, point.displacement_per_head, point.displacement_per_volumetric_strain,
                                             point.displacement_per_shear_strain);
    o.piezometer_head_m[j] = point.piezometer_per_head * s.head_m;
    o.fines_content[j] = quantity(s, Quantity::fines_content, j);
  }
  o.eroded_fraction = eroded_fraction(s);
  o.discharge_m2_s = params_.discharge_shape_factor * params_.soil.permeability.initial_m_s * s.head_m / r;
  const bool outside = s.head_m < settings_.calibrated_head_min_m || s.head_m > settings_.calibrated_head_max_m;
  o.flags = (failed ? SUFFUSION_FLAG_FAILED : 0u) | (outside ? SUFFUSION_FLAG_OUTSIDE_CALIBRATION : 0u);
  return o;
}

DamOutput DamModel::output() const { return output_of(state_); }

suffusion_status DamModel::step(const DamReading& reading, DamOutput& output) {
  if (!dam_detail::valid_reading(reading)) return SUFFUSION_ERROR_INVALID_READING;
  if (!(reading.time_s > state_.time_s)) return SUFFUSION_ERROR_TIME_NOT_INCREASING;
  State s = state_;  // the model changes only when the step completes
  long steps_left = SUFFUSION_MAX_STEPS_PER_CALL;
  if (advance(s, reading.time_s, reading.head_m, steps_left, [](const State&) { return true; }) ==
      MarchEnd::out_of_steps) {
    return SUFFUSION_ERROR_TOO_MANY_STEPS;
  }
  state_ = s;
  output = output_of(state_);
  return SUFFUSION_OK;
}

}  // namespace suffusion
