#include "suffusion/cfd/seepage.hpp"

#include <Eigen/SparseCholesky>
#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace suffusion::cfd {

namespace {

// A cell that holds no grain centre (a large pore) conducts this many times the best-conducting
// cell with grains: it offers next to no resistance, and the system stays well conditioned.
constexpr double empty_cell_conductance_factor = 100.0;

// Face transmissibilities T = c_face A / d: the harmonic mean of the two cells' conductances a
// cell apart; the cell's own half a cell from an inlet or outlet face; none through walls.
FaceValues transmissibilities(const FluidGrid& grid, const std::vector<double>& conductance) {
  const Eigen::Vector3i& c = grid.cells;
  const Eigen::Vector3d area = face_areas_m2(grid);
  FaceValues t = zero_faces(grid);
  for_each_cell(grid, [&](int i, int j, int k) {
    const double mine = conductance[grid.index(i, j, k)];
    for (int a = 0; a < 3; ++a) {
      const double per_length = area[a] / grid.cell_m[a];
      int lower[3] = {i, j, k};
      lower[a] -= 1;
      double& face = t[static_cast<std::size_t>(a)][face_index(grid, a, i, j, k)];
      if (lower[a] >= 0) {
        const double other = conductance[grid.index(lower[0], lower[1], lower[2])];
        face = 2.0 * mine * other / (mine + other) * per_length;
      } else if (a == 2) {
        face = 2.0 * mine * per_length;
      }
      if (a == 2 && k == c.z() - 1) t[2][face_index(grid, 2, i, j, k + 1)] = 2.0 * mine * per_length;
    }
  });
  return t;
}

// Volume fluxes Q = T (p_lower - p_upper) through every face.
FaceValues face_fluxes(const FluidGrid& grid, const FaceValues& t, const Eigen::VectorXd& p, double inlet_Pa,
                       double outlet_Pa) {
  const Eigen::Vector3i& c = grid.cells;
  FaceValues q = zero_faces(grid);
  for_each_face(grid, [&](int a, int i, int j, int k, std::size_t f) {
    const double tf = t[static_cast<std::size_t>(a)][f];
    if (tf == 0.0) return;
    int lower[3] = {i, j, k};
    lower[a] -= 1;
    const int ijk[3] = {i, j, k};
    const double p_lower = lower[a] >= 0 ? p[static_cast<Eigen::Index>(grid.index(lower[0], lower[1], lower[2]))] : inlet_Pa;
    const double p_upper = ijk[a] < c[a] ? p[static_cast<Eigen::Index>(grid.index(i, j, k))] : outlet_Pa;
    q[static_cast<std::size_t>(a)][f] = tf * (p_lower - p_upper);
  });
  return q;
}

}  // namespace

FlowField solve_seepage(const FluidGrid& grid, const dem::Particles& particles, const SeepageSettings& s,
                        const FlowField* start) {
  const VoidFraction voids = void_fraction(grid, particles, s.min_fluid_fraction, s.smoothing_passes);
  FlowField field;
  field.fluid_fraction = voids.fluid_fraction;
  field.clamped_cells = voids.clamped_cells;
  const std::size_t n = grid.size();
  const double volume = grid.cell_volume_m3();

  // The drag is evaluated at the mean of the last two velocities: with the last one alone the
  // iterations alternate about the solution and converge at the rate b|w| / (a + b|w|) of
  // K = a + b|w| (slow at high Re_p); the mean makes that rate (1 - b|w|/(a + b|w|)) / 2.
  std::vector<Eigen::Vector3d> drag_velocity(n, Eigen::Vector3d::Zero());
  const bool warm = start != nullptr && start->velocity_m_s.size() == n;
  if (warm) drag_velocity = start->velocity_m_s;
  Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>> solver;
  double previous_flow = warm ? start->flow_rate_m3_s : 0.0;
  for (int iteration = 1; iteration <= s.max_iterations; ++iteration) {
    const std::vector<double> sums =
        cell_exchange(grid, particles, s.drag, s.fluid, field.fluid_fraction, drag_velocity).coefficient_kg_s;
    std::vector<double> conductance(n, 0.0);
    double largest = 0.0;
    field.empty_cells = 0;
    for (std::size_t k = 0; k < n; ++k) {
      if (sums[k] > 0.0) {
        conductance[k] = field.fluid_fraction[k] * field.fluid_fraction[k] * volume / sums[k];
        largest = std::max(largest, conductance[k]);
      } else {
        ++field.empty_cells;
      }
    }
    if (largest == 0.0) throw std::invalid_argument("seepage: no cell of the grid holds a grain");
    for (double& c_k : conductance) {
      if (c_k == 0.0) c_k = empty_cell_conductance_factor * largest;
    }
    const FaceValues t = transmissibilities(grid, conductance);
    const PressureEquation eq = pressure_equation(grid, t, s.inlet_pressure_Pa, s.outlet_pressure_Pa);
    if (iteration == 1) solver.analyzePattern(eq.matrix);
    solver.factorize(eq.matrix);
    if (solver.info() != Eigen::Success) throw std::runtime_error("seepage: the pressure matrix is singular");
    const Eigen::VectorXd p = solver.solve(eq.rhs);
    fill_cell_fields(grid, p, face_fluxes(grid, t, p, s.inlet_pressure_Pa, s.outlet_pressure_Pa), s.inlet_pressure_Pa,
                     s.outlet_pressure_Pa, field);
    for (std::size_t k = 0; k < n; ++k) {
      drag_velocity[k] =
          iteration == 1 && !warm ? field.velocity_m_s[k] : 0.5 * (drag_velocity[k] + field.velocity_m_s[k]);
    }
    field.iterations = iteration;
    const double change = std::fabs(field.flow_rate_m3_s - previous_flow);
    if (change <= s.tolerance * std::fabs(field.flow_rate_m3_s)) return field;
    previous_flow = field.flow_rate_m3_s;
  }
  throw std::runtime_error("seepage: the Picard iterations did not converge in " + std::to_string(s.max_iterations));
}

}  // namespace suffusion::cfd
