// The dam model's state and its sub-step (dam_model.hpp has the equations), and stepping.
#include "suffusion/predictor/dam_model.hpp"

#include <cmath>

#include "dam_march.hpp"

namespace suffusion {

namespace {

// e of a porosity.
double void_ratio_of(double porosity) { return porosity / (1.0 - porosity); }

// x_lag at the end of a sub-step of the filter tau dx_lag/dt = x - x_lag with x linear from x0
// to x1: x1 + (x_lag0 - x0) E - (x1 - x0) tau/dt (1 - E), E = exp(-dt/tau). tau = 0: x1.
struct LagStep {
  double decay;  // E
  double ramp;   // tau/dt (1 - E): 1 - E as expm1, so that it stays exact for dt << tau

  LagStep(double tau_s, double dt_s)
      : decay(tau_s > 0.0 ? std::exp(-dt_s / tau_s) : 0.0),
        ramp(tau_s > 0.0 ? -tau_s / dt_s * std::expm1(-dt_s / tau_s) : 0.0) {}
  double operator()(double lagged, double x0, double x1) const {
    return x1 + (lagged - x0) * decay - (x1 - x0) * ramp;
  }
};

}  // namespace

DamModel::DamModel(const DamModelParams& params, const DamSettings& settings)
    : params_(params),
      settings_(settings),
      soil_at_stress_{},
      stable_solid_((1.0 - params.soil.initial_porosity) * (1.0 - params.soil.initial_fines_content)),
      initial_fines_volume_((1.0 - params.soil.initial_porosity) * params.soil.initial_fines_content),
      free_share_(1.0),
      state_{0.0, params.initial_head_m, 0.0, {}} {
  const DamSoilParams& soil = params_.soil;
  const double e_0 = void_ratio_of(soil.initial_porosity);
  for (int i = 0; i < params_.cell_count; ++i) {
    const DamCellParams& cell = params_.cells[i];
    free_share_ -= cell.resistance_share;
    soil_at_stress_[i] = at_stress(soil.critical_state, cell.mean_stress_Pa, cell.deviatoric_stress_Pa);
    CellState& c = state_.cells[i];
    c.fines_content = soil.initial_fines_content;
    c.porosity = soil.initial_porosity;
    c.permeability_m_s = permeability(soil.permeability, c.porosity, c.fines_content, soil.initial_porosity,
                                      soil.initial_fines_content);
    if (soil.suffusion_strains) {
      c.strain_terms = constant_stress_terms(soil_at_stress_[i], e_0, soil.initial_fines_content);
    }
  }
}

double DamModel::resistance(const State& s) const {
  const double k_0 = params_.soil.permeability.initial_m_s;
  double r = free_share_;
  for (int i = 0; i < params_.cell_count; ++i) {
    r += params_.cells[i].resistance_share * k_0 / s.cells[i].permeability_m_s;
  }
  return r;
}

double DamModel::gradient(int i, double permeability_m_s, double head_m, double resistance_share_sum) const {
  return params_.cells[i].gradient_per_head * head_m * (params_.soil.permeability.initial_m_s / permeability_m_s) /
         resistance_share_sum;
}

// beta of d(f_c - f_rhs)/dt = -beta (f_c - f_rhs): n_hat (1 - f_c)^2 / A per unit of f_c - f_rhs,
// n_hat being linear in it (0 where nothing is left to erode).
double DamModel::decay_rate(int i, double fines_content, double permeability_m_s, double head_m,
                            double r) const {
  const DamSoilParams& soil = params_.soil;
  const double erodible = fines_content - soil.erosion.residual_fines_content;
  if (!(erodible > 0.0)) return 0.0;
  const double velocity = permeability_m_s * gradient(i, permeability_m_s, head_m, r);
  const double n_hat = params_.erosion_scale *
                       volume_exchange_rate(soil.erosion, {velocity, params_.cells[i].mean_stress_Pa, fines_content,
                                                           soil.initial_fines_content});
  const double solid = 1.0 - fines_content;
  return n_hat / erodible * solid * solid / stable_solid_;
}

// The predictor-corrector of the erosion: beta at the start gives the half-step state, beta
// there (at the midpoint head) the step from the start.
void DamModel::erode(State& s, double dt, double h_start, double h_mid) const {
  const DamSoilParams& soil = params_.soil;
  const double f_rhs = soil.erosion.residual_fines_content;
  const auto state_at = [&](CellState& c, double fines_content) {
    c.fines_content = fines_content;
    c.porosity = 1.0 - stable_solid_ / (1.0 - fines_content);  // the stable solid, Eq 7.8
    c.permeability_m_s =
        permeability(soil.permeability, c.porosity, fines_content, soil.initial_porosity, soil.initial_fines_content);
  };
  State half = s;
  const double r_start = resistance(s);
  for (int i = 0; i < params_.cell_count; ++i) {
    const CellState& c = s.cells[i];
    const double beta = decay_rate(i, c.fines_content, c.permeability_m_s, h_start, r_start);
    if (beta > 0.0) state_at(half.cells[i], f_rhs + (c.fines_content - f_rhs) * std::exp(-0.5 * beta * dt));
  }
  const double r_half = resistance(half);
  for (int i = 0; i < params_.cell_count; ++i) {
    const CellState& h = half.cells[i];
    const double beta = decay_rate(i, h.fines_content, h.permeability_m_s, h_mid, r_half);
    CellState& c = s.cells[i];
    if (beta > 0.0) state_at(c, f_rhs + (c.fines_content - f_rhs) * std::exp(-beta * dt));
  }
}

// The strains of the cell's erosion since its terms were taken (Eqs 6.41-6.43); an infinite
// increment fails it.
void DamModel::strain(CellState& c, int i) const {
  if (c.failed) return;
  const ConstantStressTerms after = constant_stress_terms(soil_at_stress_[i], void_ratio_of(c.porosity), c.fines_content);
  const StrainIncrement d = constant_stress_strain_increment(soil_at_stress_[i], c.strain_terms, after);
  if (!std::isfinite(d.volumetric) || !std::isfinite(d.shear)) {
    c.failed = true;
    return;
  }
  c.volumetric_strain += d.volumetric;
  c.shear_strain += d.shear;
  c.strain_terms = after;
}

void DamModel::substep(State& s, double t_end, double h_end) const {
  const double dt = t_end - s.time_s, h_start = s.head_m;
  erode(s, dt, h_start, 0.5 * (h_start + h_end));
  const LagStep strain_lag(params_.strain_lag_s, dt);
  for (int i = 0; i < params_.cell_count; ++i) {
    CellState& c = s.cells[i];
    const double volumetric_before = c.volumetric_strain, shear_before = c.shear_strain;
    if (params_.soil.suffusion_strains) strain(c, i);
    c.lagged_volumetric_strain = strain_lag(c.lagged_volumetric_strain, volumetric_before, c.volumetric_strain);
    c.lagged_shear_strain = strain_lag(c.lagged_shear_strain, shear_before, c.shear_strain);
  }
  s.lagged_head_m = LagStep(params_.head_lag_s, dt)(s.lagged_head_m, h_start, h_end);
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
  const double r = resistance(s);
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
