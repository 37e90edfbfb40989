#include "suffusion/cfd/seepage.hpp"

#include <Eigen/SparseCholesky>
#include <Eigen/SparseCore>
#include <algorithm>
#include <cmath>
#include <optional>
#include <stdexcept>
#include <string>

namespace suffusion::cfd {

namespace {

constexpr double pi = 3.141592653589793238462643383279502884;
// A cell that holds no grain centre (a large pore) conducts this many times the best-conducting
// cell with grains: it offers next to no resistance, and the system stays well conditioned.
constexpr double empty_cell_conductance_factor = 100.0;

// sum_i K_i of each cell's spheres at the cells' interstitial speeds.
std::vector<double> exchange_sums(const FluidGrid& grid, const dem::Particles& p, const SeepageSettings& s,
                                  const std::vector<double>& alpha, const std::vector<Eigen::Vector3d>& velocity) {
  std::vector<double> sums(grid.size(), 0.0);
  for (std::size_t i = 0; i < p.size(); ++i) {
    const std::optional<std::size_t> cell = grid.cell_of(p.position_m[i]);
    if (!cell) continue;
    const double speed = velocity[*cell].norm() / alpha[*cell];
    sums[*cell] += drag_exchange_kg_s(s.drag, s.fluid, alpha[*cell], 2.0 * p.radius_m[i], speed);
  }
  return sums;
}

}  // namespace

SeepageField solve_seepage(const FluidGrid& grid, const dem::Particles& particles, const SeepageSettings& s) {
  const VoidFraction voids = void_fraction(grid, particles, s.min_fluid_fraction, s.smoothing_passes);
  SeepageField field;
  field.fluid_fraction = voids.fluid_fraction;
  field.clamped_cells = voids.clamped_cells;
  const std::size_t n = grid.size();
  const Eigen::Vector3d h = grid.cell_m;
  const Eigen::Vector3d area(h.y() * h.z(), h.x() * h.z(), h.x() * h.y());  // of the faces normal to x, y, z
  const double volume = grid.cell_volume_m3();
  const Eigen::Vector3i& c = grid.cells;
  field.velocity_m_s.assign(n, Eigen::Vector3d::Zero());
  field.pressure_Pa.assign(n, 0.5 * (s.inlet_pressure_Pa + s.outlet_pressure_Pa));

  // The drag is evaluated at the mean of the last two velocities: with the last one alone the
  // iterations alternate about the solution and converge at the rate b|w| / (a + b|w|) of
  // K = a + b|w| (slow at high Re_p); the mean makes that rate (1 - b|w|/(a + b|w|)) / 2.
  std::vector<Eigen::Vector3d> drag_velocity(n, Eigen::Vector3d::Zero());
  double previous_flow = 0.0;
  for (int iteration = 1; iteration <= s.max_iterations; ++iteration) {
    const std::vector<double> sums = exchange_sums(grid, particles, s, field.fluid_fraction, drag_velocity);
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
    // Face transmissibilities T = c_face A / h across axis `a`; a boundary face is half a cell away.
    auto face = [&](std::size_t one, std::size_t other, int a) {
      return 2.0 * conductance[one] * conductance[other] / (conductance[one] + conductance[other]) * area[a] / h[a];
    };
    auto boundary = [&](std::size_t one) { return conductance[one] * area.z() / (0.5 * h.z()); };
    std::vector<Eigen::Triplet<double>> entries;
    Eigen::VectorXd rhs = Eigen::VectorXd::Zero(static_cast<Eigen::Index>(n));
    for (int k = 0; k < c.z(); ++k) {
      for (int j = 0; j < c.y(); ++j) {
        for (int i = 0; i < c.x(); ++i) {
          const std::size_t me = grid.index(i, j, k);
          const auto row = static_cast<int>(me);
          double diagonal = 0.0;
          auto link = [&](int ii, int jj, int kk, int a) {
            if (ii < 0 || jj < 0 || ii >= c.x() || jj >= c.y() || kk < 0 || kk >= c.z()) return;
            const std::size_t other = grid.index(ii, jj, kk);
            const double t = face(me, other, a);
            diagonal += t;
            entries.emplace_back(row, static_cast<int>(other), -t);
          };
          link(i - 1, j, k, 0);
          link(i + 1, j, k, 0);
          link(i, j - 1, k, 1);
          link(i, j + 1, k, 1);
          link(i, j, k - 1, 2);
          link(i, j, k + 1, 2);
          if (k == 0) {
            diagonal += boundary(me);
            rhs[row] += boundary(me) * s.inlet_pressure_Pa;
          }
          if (k == c.z() - 1) {
            diagonal += boundary(me);
            rhs[row] += boundary(me) * s.outlet_pressure_Pa;
          }
          entries.emplace_back(row, row, diagonal);
        }
      }
    }
    Eigen::SparseMatrix<double> matrix(static_cast<Eigen::Index>(n), static_cast<Eigen::Index>(n));
    matrix.setFromTriplets(entries.begin(), entries.end());
    const Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>> solver(matrix);
    if (solver.info() != Eigen::Success) throw std::runtime_error("seepage: the pressure matrix is singular");
    const Eigen::VectorXd p = solver.solve(rhs);
    for (std::size_t k = 0; k < n; ++k) field.pressure_Pa[k] = p[static_cast<Eigen::Index>(k)];

    // Face fluxes, cell velocities (mean of the two faces per axis) and gradients.
    field.flow_rate_m3_s = 0.0;
    field.inflow_m3_s = 0.0;
    field.pressure_gradient_Pa_m.assign(n, Eigen::Vector3d::Zero());
    for (int k = 0; k < c.z(); ++k) {
      for (int j = 0; j < c.y(); ++j) {
        for (int i = 0; i < c.x(); ++i) {
          const std::size_t me = grid.index(i, j, k);
          const int ijk[3] = {i, j, k};
          Eigen::Vector3d velocity = Eigen::Vector3d::Zero(), gradient = Eigen::Vector3d::Zero();
          for (int a = 0; a < 3; ++a) {
            double below = 0.0, above = 0.0;  // face velocities, +axis positive
            double p_below = field.pressure_Pa[me], p_above = field.pressure_Pa[me];
            double d_below = 0.0, d_above = 0.0;
            int lo[3] = {i, j, k}, hi[3] = {i, j, k};
            lo[a] -= 1;
            hi[a] += 1;
            if (ijk[a] > 0) {
              const std::size_t o = grid.index(lo[0], lo[1], lo[2]);
              below = face(me, o, a) * (field.pressure_Pa[o] - field.pressure_Pa[me]) / area[a];
              p_below = field.pressure_Pa[o];
              d_below = h[a];
            } else if (a == 2) {
              below = boundary(me) * (s.inlet_pressure_Pa - field.pressure_Pa[me]) / area.z();
              p_below = s.inlet_pressure_Pa;
              d_below = 0.5 * h.z();
              field.inflow_m3_s += below * area.z();
            }
            if (ijk[a] < c[a] - 1) {
              const std::size_t o = grid.index(hi[0], hi[1], hi[2]);
              above = face(me, o, a) * (field.pressure_Pa[me] - field.pressure_Pa[o]) / area[a];
              p_above = field.pressure_Pa[o];
              d_above = h[a];
            } else if (a == 2) {
              above = boundary(me) * (field.pressure_Pa[me] - s.outlet_pressure_Pa) / area.z();
              p_above = s.outlet_pressure_Pa;
              d_above = 0.5 * h.z();
              field.flow_rate_m3_s += above * area.z();
            }
            velocity[a] = 0.5 * (below + above);
            gradient[a] = d_below + d_above > 0.0 ? (p_above - p_below) / (d_below + d_above) : 0.0;
          }
          field.velocity_m_s[me] = velocity;
          field.pressure_gradient_Pa_m[me] = gradient;
        }
      }
    }
    for (std::size_t k = 0; k < n; ++k) {
      drag_velocity[k] = iteration == 1 ? field.velocity_m_s[k] : 0.5 * (drag_velocity[k] + field.velocity_m_s[k]);
    }
    field.iterations = iteration;
    const double change = std::fabs(field.flow_rate_m3_s - previous_flow);
    if (change <= s.tolerance * std::fabs(field.flow_rate_m3_s)) return field;
    previous_flow = field.flow_rate_m3_s;
  }
  throw std::runtime_error("seepage: the Picard iterations did not converge in " + std::to_string(s.max_iterations));
}

std::vector<Eigen::Vector3d> seepage_forces_N(const FluidGrid& grid, const dem::Particles& p,
                                              const SeepageSettings& s, const SeepageField& field) {
  std::vector<Eigen::Vector3d> forces(p.size(), Eigen::Vector3d::Zero());
  for (std::size_t i = 0; i < p.size(); ++i) {
    const std::optional<std::size_t> cell = grid.cell_of(p.position_m[i]);
    if (!cell) continue;
    const double alpha = field.fluid_fraction[*cell];
    const Eigen::Vector3d w = field.velocity_m_s[*cell] / alpha - p.velocity_m_s[i];
    const double r = p.radius_m[i];
    forces[i] = drag_force_N(s.drag, s.fluid, alpha, 2.0 * r, w) -
                4.0 / 3.0 * pi * r * r * r * field.pressure_gradient_Pa_m[*cell];
  }
  return forces;
}

}  // namespace suffusion::cfd
