#include "suffusion/cfd/navier_stokes.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace suffusion::cfd {

namespace {

struct FaceAt {
  int axis;
  int ijk[3];
};

// Which faces carry an unknown velocity: all interior ones, and the inlet and outlet faces;
// the lateral boundary faces are walls.
bool solved(const FluidGrid& grid, const FaceAt& f) {
  return f.axis == 2 || (f.ijk[f.axis] > 0 && f.ijk[f.axis] < grid.cells[f.axis]);
}

template <class Visit>
void for_each_solved_face(const FluidGrid& grid, Visit visit) {
  for_each_face(grid, [&](int a, int i, int j, int k, std::size_t index) {
    const FaceAt f{a, {i, j, k}};
    if (solved(grid, f)) visit(f, index);
  });
}

// The velocity normal to the faces of f's axis, one face along axis b from f, with the ghost
// values of the boundaries: no slip on the lateral walls, zero normal gradient at inlet and outlet.
double neighbour(const FluidGrid& grid, const FaceValues& u, const FaceAt& f, int b, int step, double own) {
  int at[3] = {f.ijk[0], f.ijk[1], f.ijk[2]};
  at[b] += step;
  const int extent = grid.cells[b] + (b == f.axis ? 1 : 0);
  if (at[b] < 0 || at[b] >= extent) return b == 2 || b == f.axis ? own : -own;
  return u[static_cast<std::size_t>(f.axis)][face_index(grid, f.axis, at[0], at[1], at[2])];
}

// The velocity component b (!= f's axis) at face f: the mean over the cells beside f of their
// two b-faces.
double across(const FluidGrid& grid, const FaceValues& u, const FaceAt& f, int b) {
  double sum = 0.0;
  int cells = 0;
  for (int side = -1; side <= 0; ++side) {
    int cell[3] = {f.ijk[0], f.ijk[1], f.ijk[2]};
    cell[f.axis] += side;
    if (cell[f.axis] < 0 || cell[f.axis] >= grid.cells[f.axis]) continue;
    int upper[3] = {cell[0], cell[1], cell[2]};
    upper[b] += 1;
    const std::vector<double>& ub = u[static_cast<std::size_t>(b)];
    sum += 0.5 * (ub[face_index(grid, b, cell[0], cell[1], cell[2])] + ub[face_index(grid, b, upper[0], upper[1], upper[2])]);
    ++cells;
  }
  return sum / cells;
}

// The cells on either side of face f (-1 where f is a boundary face).
std::pair<long, long> sides(const FluidGrid& grid, const FaceAt& f) {
  int lower[3] = {f.ijk[0], f.ijk[1], f.ijk[2]};
  lower[f.axis] -= 1;
  const long below = lower[f.axis] >= 0 ? static_cast<long>(grid.index(lower[0], lower[1], lower[2])) : -1;
  const long above = f.ijk[f.axis] < grid.cells[f.axis] ? static_cast<long>(grid.index(f.ijk[0], f.ijk[1], f.ijk[2])) : -1;
  return {below, above};
}

}  // namespace

NavierStokesFlow::NavierStokesFlow(const FluidGrid& grid, const NavierStokesSettings& settings)
    : settings_(settings), cells_(grid.cells), velocity_(zero_faces(grid)) {
  if (!(settings.fluid.density_kg_m3 > 0.0 && settings.fluid.viscosity_Pa_s > 0.0)) {
    throw std::invalid_argument("Navier-Stokes: need fluid density > 0 and viscosity > 0");
  }
  if (!(settings.max_courant > 0.0 && settings.max_courant <= 1.0)) {
    throw std::invalid_argument("Navier-Stokes: max_courant must lie in (0, 1]");
  }
  field_.velocity_m_s.assign(grid.size(), Eigen::Vector3d::Zero());
}

void NavierStokesFlow::set_pressures(double inlet_Pa, double outlet_Pa) {
  settings_.inlet_pressure_Pa = inlet_Pa;
  settings_.outlet_pressure_Pa = outlet_Pa;
}

const FlowField& NavierStokesFlow::advance(const FluidGrid& grid, const dem::Particles& particles, double dt_s) {
  if (grid.cells != cells_) throw std::invalid_argument("Navier-Stokes: the grid's cell count changed");
  if (!(dt_s > 0.0)) throw std::invalid_argument("Navier-Stokes: the time step must be > 0");
  const NavierStokesSettings& s = settings_;
  const VoidFraction voids = void_fraction(grid, particles, s.min_fluid_fraction, s.smoothing_passes);
  const std::vector<double>& alpha = voids.fluid_fraction;
  const CellExchange exchange = cell_exchange(grid, particles, s.drag, s.fluid, alpha, field_.velocity_m_s);
  const double volume = grid.cell_volume_m3();

  // Face values of alpha_f, beta and beta v_bar (flow_field.hpp faces).
  FaceValues alpha_f = zero_faces(grid), beta_f = zero_faces(grid), beta_v_f = zero_faces(grid);
  std::size_t empty = 0;
  for (std::size_t c = 0; c < grid.size(); ++c) empty += exchange.coefficient_kg_s[c] == 0.0 ? 1 : 0;
  for_each_solved_face(grid, [&](const FaceAt& f, std::size_t index) {
    const auto [below, above] = sides(grid, f);
    double a_sum = 0.0, resistance = 0.0, k_sum = 0.0, kv_sum = 0.0;
    int count = 0;
    for (const long cell : {below, above}) {
      if (cell < 0) continue;
      const auto c = static_cast<std::size_t>(cell);
      a_sum += alpha[c];
      resistance += exchange.coefficient_kg_s[c] / (volume * alpha[c] * alpha[c]);
      k_sum += exchange.coefficient_kg_s[c];
      kv_sum += exchange.momentum_N[c][f.axis];
      ++count;
    }
    const auto a = static_cast<std::size_t>(f.axis);
    alpha_f[a][index] = a_sum / count;
    beta_f[a][index] = alpha_f[a][index] * alpha_f[a][index] * resistance / count;
    beta_v_f[a][index] = k_sum > 0.0 ? beta_f[a][index] * kv_sum / k_sum : 0.0;
  });

  std::vector<double> alpha_rate;
  if (s.void_fraction_rate && fluid_fraction_.size() == alpha.size()) {
    alpha_rate.resize(alpha.size());
    for (std::size_t c = 0; c < alpha.size(); ++c) alpha_rate[c] = (alpha[c] - fluid_fraction_[c]) / dt_s;
  }

  // Sub-steps for the explicit terms.
  const Eigen::Vector3d& h = grid.cell_m;
  double fastest = 0.0;
  for (const std::vector<double>& u : velocity_) {
    for (const double v : u) fastest = std::max(fastest, std::fabs(v));
  }
  const double inverse_h2 = (h.array().square().inverse()).sum();
  double limit = s.max_courant * s.fluid.density_kg_m3 / (2.0 * s.fluid.viscosity_Pa_s * inverse_h2);
  if (fastest > 0.0) limit = std::min(limit, s.max_courant * h.minCoeff() / fastest);
  const int steps = std::max(1, static_cast<int>(std::ceil(dt_s / limit)));
  for (int k = 0; k < steps; ++k) sub_step(grid, alpha_f, beta_f, beta_v_f, alpha_rate, dt_s / steps);

  fluid_fraction_ = alpha;
  field_.fluid_fraction = alpha;
  field_.clamped_cells = voids.clamped_cells;
  field_.empty_cells = empty;
  field_.iterations = steps;
  return field_;
}

void NavierStokesFlow::sub_step(const FluidGrid& grid, const FaceValues& alpha_f, const FaceValues& beta_f,
                                const FaceValues& beta_v_f, const std::vector<double>& alpha_rate, double dt) {
  const NavierStokesSettings& s = settings_;
  const double rho = s.fluid.density_kg_m3, mu = s.fluid.viscosity_Pa_s;
  const Eigen::Vector3d& h = grid.cell_m;
  const Eigen::Vector3d area = face_areas_m2(grid);
  const FaceValues& u = velocity_;

  // 1. Predictor, and the projection's coefficients D_f and transmissibilities.
  FaceValues predicted = zero_faces(grid), d_f = zero_faces(grid), t = zero_faces(grid);
  for_each_solved_face(grid, [&](const FaceAt& f, std::size_t index) {
    const auto a = static_cast<std::size_t>(f.axis);
    const double own = u[a][index];
    double convection = 0.0, laplacian = 0.0;
    for (int b = 0; b < 3; ++b) {
      const double below = neighbour(grid, u, f, b, -1, own), above = neighbour(grid, u, f, b, +1, own);
      const double carrier = b == f.axis ? own : across(grid, u, f, b);
      convection += carrier * (carrier > 0.0 ? own - below : above - own) / h[b];
      laplacian += (above - 2.0 * own + below) / (h[b] * h[b]);
    }
    const double al = alpha_f[a][index];
    const double inertia = rho * al / dt;
    const double diagonal = inertia + beta_f[a][index];
    predicted[a][index] = (inertia * own - rho * al * convection + mu * al * laplacian + beta_v_f[a][index]) / diagonal;
    d_f[a][index] = al / diagonal;
    const bool boundary = f.ijk[f.axis] == 0 || f.ijk[f.axis] == grid.cells[f.axis];
    t[a][index] = area[f.axis] * al * d_f[a][index] / (boundary ? 0.5 * h[f.axis] : h[f.axis]);
  });

  // 2. Projection: sum_f T_f (p_c - p_beyond) = -(net outflow of alpha_f u*) - V d(alpha_f)/dt.
  std::vector<double> source(grid.size(), 0.0);
  for_each_solved_face(grid, [&](const FaceAt& f, std::size_t index) {
    const auto a = static_cast<std::size_t>(f.axis);
    const double flux = area[f.axis] * alpha_f[a][index] * predicted[a][index];
    const auto [below, above] = sides(grid, f);
    if (below >= 0) source[static_cast<std::size_t>(below)] -= flux;
    if (above >= 0) source[static_cast<std::size_t>(above)] += flux;
  });
  for (std::size_t c = 0; c < alpha_rate.size(); ++c) source[c] -= grid.cell_volume_m3() * alpha_rate[c];
  const PressureEquation eq = pressure_equation(grid, t, s.inlet_pressure_Pa, s.outlet_pressure_Pa, source);
  if (!pattern_analysed_) {
    solver_.analyzePattern(eq.matrix);
    pattern_analysed_ = true;
  }
  solver_.factorize(eq.matrix);
  if (solver_.info() != Eigen::Success) throw std::runtime_error("Navier-Stokes: the pressure matrix is singular");
  const Eigen::VectorXd p = solver_.solve(eq.rhs);

  FaceValues flux = zero_faces(grid);
  for_each_solved_face(grid, [&](const FaceAt& f, std::size_t index) {
    const auto a = static_cast<std::size_t>(f.axis);
    const auto [below, above] = sides(grid, f);
    const double p_below = below >= 0 ? p[below] : s.inlet_pressure_Pa;
    const double p_above = above >= 0 ? p[above] : s.outlet_pressure_Pa;
    const double distance = below >= 0 && above >= 0 ? h[f.axis] : 0.5 * h[f.axis];
    velocity_[a][index] = predicted[a][index] - d_f[a][index] * (p_above - p_below) / distance;
    flux[a][index] = area[f.axis] * alpha_f[a][index] * velocity_[a][index];
  });
  fill_cell_fields(grid, p, flux, s.inlet_pressure_Pa, s.outlet_pressure_Pa, field_);
}

}  // namespace suffusion::cfd
