// The dam reduced-order model: the settlement, horizontal displacement, piezometer heads, fines
// content and seepage discharge of a dam from one reading, the head drop h [m] at the seepage
// point of its foundation, in microseconds a day of readings. Its reference is fem_ref's
// five-field dam FEM (thesis §7.4); training/ fits its factors (a_i, rho_i, the influence
// weights, the lags, the erosion scale) to FEM runs.
//
// N cells (N <= 16) stand for the soil along the flow path from the seepage point, each a soil
// element at its own fixed p', q. Per cell i the state is f_c,i and phi_i, tied by the stable
// solid (1 - phi)(1 - f_c) = (1 - phi_0)(1 - f_c0) = A (thesis Eq 7.8 with J = 1), the
// accumulated erosion strains eps_v,i, eps_d,i and a failed flag; the model holds the lagged
// head h_lag and the lagged strains.
//
//   k_i   = k(phi_i, f_c,i)                            permeability.hpp (Eqs 6.16, 7.10), k_0 at the start
//   R     = sum_i rho_i k_0/k_i + (1 - sum_i rho_i)    the path's resistance, in series (1 at the start)
//   i_i   = a_i h (k_0/k_i) / R,   v_i = k_i i_i       gradient, Darcy flux (fem_ref's |q|)
//   n_hat = erosion_scale * n_hat_7.42(v_i, p'_i, f_c,i)   erosion_residual_fines.hpp (Eq 7.42, f_c - f_rhs)
//   d(1 - phi)/dt = -n_hat  =>  d f_c/dt = -(1 - f_c)^2 n_hat / A = -beta (f_c - f_rhs)
//   d(eps_v, eps_d) = constant_stress_strain_increment at (p'_i, q_i)   (Eqs 6.41-6.43)
//   tau dx_lag/dt = x - x_lag     for h (tau_h) and each cell's eps_v, eps_d (tau_e)
//   s_j   = c_j h_lag + sum_i (w^v_ji eps_v,i,lag + w^d_ji eps_d,i,lag)   settlement (and so the
//           horizontal displacement, with its own weights)
//   piezometer head b_j h;  Q = S k_0 h / R;  eroded fraction = sum_i area_i [(1 - phi_0) f_c0
//           - (1 - phi_i) f_c,i] / total_fines_m2
//
// Integration: the head is linear in time between readings; what is left of an interval is cut
// into the fewest equal sub-steps of at most max_step_s and short enough that no cell's rate at
// the sub-step's start, -d f_c/dt = beta (f_c - f_rhs), takes more than max_erosion_per_step of
// its erodible fines f_c0 - f_rhs (re-chosen after each sub-step). n_hat is linear in f_c - f_rhs,
// so each sub-step advances f_c - f_rhs by exp(-beta dt), unconditionally stable and exact for
// constant beta, with beta at the sub-step's midpoint (beta of the start state and head gives
// the half-step state; beta there, at the midpoint head, the full step from the start): second
// order. No erosion once f_c <= f_rhs. The strains take the increment from the old (e, f_c) to
// the new; an infinite one (eta >= M_p) fails the cell, which then stops straining, as a failed
// Gauss point of fem_ref does, and keeps eroding. The lags take the exact solution of the
// first-order filter for x linear over the sub-step (tau = 0: x_lag = x). h_lag starts at 0
// although h(0) = initial_head_m: the shares are measured from the undrained start.
//
// Simplifications, and why (docs/predictor.md): the cells' stresses are held (the FEM's
// stresses barely move under erosion strains of a fraction of a percent), the flow path is read
// as a series of resistances (the seepage point feeds one dominant path), and the piezometer
// heads are linear in h (the seepage problem is linear at the initial permeability).
#pragma once

#include <array>
#include <cstddef>

#include "suffusion/predictor.h"
#include "suffusion/predictor/critical_state.hpp"
#include "suffusion/predictor/erosion_residual_fines.hpp"
#include "suffusion/predictor/parameter_check.hpp"
#include "suffusion/predictor/permeability.hpp"

namespace suffusion {

inline constexpr int dam_max_cells = 16;
inline constexpr int dam_max_points = 8;

// The dam's soil as fem_ref's five-field model has it.
struct DamSoilParams {
  double initial_porosity = 0.0;       // phi_0
  double initial_fines_content = 0.0;  // f_c0
  PermeabilityParams permeability;     // k_0 = permeability.initial_m_s
  ResidualFinesErosionParams erosion;
  CriticalStateParams critical_state;  // for the strains of erosion
  bool suffusion_strains = true;       // false: no erosion strains (settlement from the head alone)
};

struct DamCellParams {
  double gradient_per_head = 0.0;     // a_i [1/m]: gradient per metre of head drop at k_0
  double resistance_share = 0.0;      // rho_i [-]: share of the path's resistance at k_0 (sum <= 1)
  double mean_stress_Pa = 0.0;        // p' > 0 (compression positive), held
  double deviatoric_stress_Pa = 0.0;  // q >= 0, held
  double area_m2 = 0.0;               // the soil it stands for, per metre of dam (> 0)
};

struct DamPointParams {
  double settlement_per_head = 0.0;    // c_j [m/m]: settlement per metre of lagged head drop
  double displacement_per_head = 0.0;  // [m/m]: horizontal displacement per metre of lagged head drop
  double piezometer_per_head = 0.0;    // b_j [-]: excess pore-pressure head [m] per metre of head drop
  std::array<double, dam_max_cells> settlement_per_volumetric_strain{};    // [m]
  std::array<double, dam_max_cells> settlement_per_shear_strain{};         // [m]
  std::array<double, dam_max_cells> displacement_per_volumetric_strain{};  // [m]
  std::array<double, dam_max_cells> displacement_per_shear_strain{};       // [m]
  int fines_cell = -1;  // the cell whose f_c the point reports; -1: none (it keeps f_c0)
};

struct DamModelParams {
  DamSoilParams soil;
  int cell_count = 0;  // 1..dam_max_cells
  std::array<DamCellParams, dam_max_cells> cells{};
  int point_count = 0;  // 0..dam_max_points
  std::array<DamPointParams, dam_max_points> points{};
  double erosion_scale = 1.0;           // > 0, multiplies lambda_e in every cell
  double discharge_shape_factor = 0.0;  // S >= 0: Q = S k_0 h / R [m^2/s per metre]
  double total_fines_m2 = 0.0;          // > 0: initial fines of the whole section per metre
  double head_lag_s = 0.0;              // tau_h >= 0 (0: none)
  double strain_lag_s = 0.0;            // tau_e >= 0 (0: none)
  double initial_head_m = 0.0;          // h at time 0
};

struct DamSettings {
  double max_step_s = 14.0 * 86400.0;  // largest sub-step (max_erosion_per_step keeps erosion accurate)
  double calibrated_head_min_m = 0.0;  // heads outside [min, max] are flagged, not refused
  double calibrated_head_max_m = 1.0e3;
  // The largest share of a cell's erodible fines (f_c0 - f_rhs) that a sub-step may take at its
  // start's rate: the sub-steps shorten while a cell erodes fast and lengthen to max_step_s when
  // none does. A large one (finite, > 0): max_step_s alone.
  double max_erosion_per_step = 0.1;
};

struct DamReading {
  double time_s;
  double head_m;  // h, 0 <= h <= 1000 m
};

struct DamOutput {
  double time_s, head_m;
  std::array<double, dam_max_cells> cell_fines_content, cell_porosity, cell_gradient, cell_volumetric_strain,
      cell_shear_strain;
  std::array<double, dam_max_points> settlement_m, horizontal_displacement_m, piezometer_head_m, fines_content;
  double eroded_fraction;  // fines detached / total_fines_m2
  double discharge_m2_s;   // Q
  unsigned flags;          // SUFFUSION_FLAG_FAILED (a cell at eta >= M_p), SUFFUSION_FLAG_OUTSIDE_CALIBRATION
};

// The first problem, naming the C ABI field (suffusion/dam.h), e.g. "cells[2].area_m2". With
// suffusion_strains, every cell must start below its peak strength (eta < M_p) and the most
// eroded soil (f_c = f_rhs) must stay a soil of Eqs 6.31-6.32 (e < 2.97).
ParameterCheck check(const DamModelParams& params);
ParameterCheck check(const DamSettings& settings);

// All memory inside the object (no heap); copyable; step, forecast and time_to_threshold
// allocate nothing and throw nothing. Errors are suffusion_status values (predictor.h): a call
// that fails changes nothing.
// The model's lags: x_lag at the end of a sub-step of dt_s of the filter tau dx_lag/dt = x - x_lag
// with x linear over it (tau = 0: x_lag = x). Public so that the training lags its series as
// the model does (dam_model.cpp).
struct LagStep {
  double decay, ramp;
  static LagStep of(double tau_s, double dt_s);
  double operator()(double lagged, double x0, double x1) const;
};

class DamModel {
 public:
  DamModel(const DamModelParams& params, const DamSettings& settings);  // both pass check()

  // Advances to the reading (INVALID_READING, TIME_NOT_INCREASING, TOO_MANY_STEPS) and writes
  // the state there.
  suffusion_status step(const DamReading& reading, DamOutput& output);
  // From the current state, unchanged: an output every interval_s up to horizon_s later (the
  // first is the current state) under `path` (absolute times after the current one; the head
  // linear between them, held after the last). INVALID_PATH, BUFFER_TOO_SMALL, TOO_MANY_STEPS.
  suffusion_status forecast(const DamReading* path, std::size_t length, double horizon_s, double interval_s,
                            DamOutput* outputs, std::size_t capacity, std::size_t* written) const;

  // settlement: rises to >= threshold at `point`; fines_content: falls to <= threshold at
  // `point`; eroded_fraction: rises to >= threshold (`point` ignored).
  enum class Quantity { settlement, fines_content, eroded_fraction };
  // The first time within horizon_s under `path` at which the quantity reaches the threshold
  // (linear within a sub-step; the current time if it has; INFINITY if it does not). A point
  // outside [0, point_count): INVALID_PARAMETER.
  suffusion_status time_to_threshold(const DamReading* path, std::size_t length, double horizon_s, Quantity quantity,
                                     int point, double threshold, double* time_s) const;

  // forecast's rows of one quantity (as time_to_threshold names it) into values[]: the same
  // rows and statuses as forecast, and INVALID_PARAMETER for a point outside [0, point_count).
  suffusion_status forecast_quantity(const DamReading* path, std::size_t length, double horizon_s, double interval_s,
                                     Quantity quantity, int point, double* values, std::size_t capacity,
                                     std::size_t* written) const;

  DamOutput output() const;  // the current state

  // For the ensemble filter (dam_filter.hpp), which corrects members between readings:
  // new parameters (of the same cells and points; they pass check()) for the state reached so
  // far, whose permeabilities and resistance follow them;
  void retune(const DamModelParams& params);
  // cell i's f_c set (clamped into [f_rhs, f_c0]) with its porosity and permeability, and
  // the strain of the change as erosion's (the correction says the fines went, so the soil
  // strained);
  void set_cell_fines_content(int cell, double fines_content);
  // and the state kept and put back, so that a failed ensemble step changes no member.
  class Snapshot;

 private:
  struct CellState {
    double fines_content, porosity, permeability_m_s;  // f_c, phi, k
    double volumetric_strain, shear_strain;            // accumulated erosion strains
    double lagged_volumetric_strain, lagged_shear_strain;
    ConstantStressTerms strain_terms;  // of (e, f_c) now: the next increment's "before"
    bool failed;
  };
  struct LagSteps {
    double step_s;  // the sub-step they are for (0: none yet)
    LagStep head, strain;
  };
  struct State {
    double time_s, head_m, lagged_head_m;
    double resistance;  // R of the cells' permeabilities
    // The last sub-step's lag filters, kept with the state: equal sub-steps (daily readings)
    // reuse them instead of two exp and two expm1 each.
    LagSteps lags;
    std::array<CellState, dam_max_cells> cells;
  };
  // What a cell's held stresses fix, computed at create.
  struct CellConstants {
    ConstantStressAtStress soil;      // for the strains
    ResidualFinesAtStress erosion;    // n_hat per unit of (f_c - f_rhs) f_c0 at a flux
    double velocity_per_unit_head;    // a_i k_0: v_i = k_i i_i = a_i k_0 h / R
    double resistance_per_unit_k;     // rho_i k_0: the cell's share of R is that / k_i
  };

  enum class MarchEnd {
    done,          // t_end reached
    stopped,       // visit returned false
    out_of_steps,  // the call's sub-steps would exceed SUFFUSION_MAX_STEPS_PER_CALL
  };
  // Marches s to (t_end, h_end), the head linear, in sub-steps (see Integration above) taken from
  // `steps_left` (the call's budget), calling visit(state) after each; out_of_steps, with s part
  // of the way (the callers drop it), when they exceed it. (dam_march.hpp)
  template <class Visit>
  MarchEnd advance(State& s, double t_end, double h_end, long& steps_left, Visit visit) const;
  // The same to t_end along `path` (s on it; `next`: the first path point after s, kept
  // between calls), a segment per path point.
  template <class Visit>
  MarchEnd march(State& s, double t_end, const DamReading* path, std::size_t length, std::size_t& next,
                 long& steps_left, Visit visit) const;
  bool valid_path(const DamReading* path, std::size_t length) const;
  // forecast's march, each row written by write_row(k, state) (dam_forecast.cpp).
  template <class WriteRow>
  suffusion_status forecast_with(const DamReading* path, std::size_t length, double horizon_s, double interval_s,
                                 std::size_t capacity, std::size_t* written, WriteRow write_row) const;
  using CellRates = std::array<double, dam_max_cells>;
  // beta of each cell at s (0 where nothing is left to erode); returns the fastest cell's rate
  // over its erodible fines, beta (f_c - f_rhs) / (f_c0 - f_rhs) [1/s].
  double decay_rates(const State& s, CellRates& beta) const;
  // beta_start: decay_rates(s) at s.
  void substep(State& s, double t_end, double h_end, const CellRates& beta_start) const;
  void erode(State& s, double dt, double h_mid, const CellRates& beta_start) const;
  void strain(CellState& cell, int i) const;
  double resistance(const State& s) const;  // R
  double porosity_at(double fines_content) const;                       // phi by the stable solid
  double permeability_at(double porosity, double fines_content) const;  // k
  double gradient(int i, double permeability_m_s, double head_m, double resistance) const;  // i_i
  double decay_rate(int i, double fines_content, double head_per_resistance) const;  // beta [1/s] at h / R
  double watched(const State& s, double per_head, const std::array<double, dam_max_cells>& per_volumetric,
                 const std::array<double, dam_max_cells>& per_shear) const;
  double eroded_fraction(const State& s) const;
  double quantity(const State& s, Quantity quantity, int point) const;
  DamOutput output_of(const State& s) const;

  // cell_constants_ and the scalars below, of params_ (stress_factors false: the cells' factors
  // at their stresses, CellConstants::erosion and ::soil, kept as they are)
  void derive_constants(bool stress_factors);
  void derive_permeabilities(State& s) const;  // each cell's k of its phi, f_c, and R

  DamModelParams params_;
  DamSettings settings_;
  std::array<CellConstants, dam_max_cells> cell_constants_;
  double stable_solid_;          // A = (1 - phi_0)(1 - f_c0)
  double initial_fines_volume_;  // (1 - phi_0) f_c0
  double free_share_;            // 1 - sum_i rho_i
  double decay_per_rate_;        // erosion_scale f_c0 / A: beta = that n_hat / ((f_c - f_rhs) f_c0) (1 - f_c)^2
  State state_;

  friend class Snapshot;
};

class DamModel::Snapshot {
 public:
  explicit Snapshot(const DamModel& model) : state_(model.state_) {}
  void restore(DamModel& model) const { model.state_ = state_; }

 private:
  State state_;
};

}  // namespace suffusion
