#include "suffusion/cfd/flow_field.hpp"

#include <numbers>
#include <optional>

namespace suffusion::cfd {

namespace {

using std::numbers::pi;

Eigen::Vector3i face_extent(const FluidGrid& grid, int axis) {
  Eigen::Vector3i extent = grid.cells;
  extent[axis] += 1;
  return extent;
}

}  // namespace

std::size_t face_count(const FluidGrid& grid, int axis) {
  return static_cast<std::size_t>(face_extent(grid, axis).prod());
}

std::size_t face_index(const FluidGrid& grid, int axis, int i, int j, int k) {
  const Eigen::Vector3i e = face_extent(grid, axis);
  return static_cast<std::size_t>(i + e.x() * (j + e.y() * k));
}

FaceValues zero_faces(const FluidGrid& grid) {
  FaceValues values;
  for (int a = 0; a < 3; ++a) values[static_cast<std::size_t>(a)].assign(face_count(grid, a), 0.0);
  return values;
}

Eigen::Vector3d face_areas_m2(const FluidGrid& grid) {
  const Eigen::Vector3d& h = grid.cell_m;
  return {h.y() * h.z(), h.x() * h.z(), h.x() * h.y()};
}

PressureEquation pressure_equation(const FluidGrid& grid, const FaceValues& transmissibility, double inlet_pressure_Pa,
                                   double outlet_pressure_Pa, const std::vector<double>& source_m3_s) {
  const Eigen::Vector3i& c = grid.cells;
  const auto n = static_cast<Eigen::Index>(grid.size());
  PressureEquation eq;
  eq.rhs = Eigen::VectorXd::Zero(n);
  std::vector<Eigen::Triplet<double>> entries;
  entries.reserve(static_cast<std::size_t>(7 * n));
  for_each_cell(grid, [&](int i, int j, int k) {
    const auto row = static_cast<Eigen::Index>(grid.index(i, j, k));
    if (!source_m3_s.empty()) eq.rhs[row] += source_m3_s[static_cast<std::size_t>(row)];
    double diagonal = 0.0;
    for (int a = 0; a < 3; ++a) {
      const std::vector<double>& t = transmissibility[static_cast<std::size_t>(a)];
      int lower[3] = {i, j, k}, upper[3] = {i, j, k};
      upper[a] += 1;
      for (int side = 0; side < 2; ++side) {
        const int* f = side == 0 ? lower : upper;
        const double tf = t[face_index(grid, a, f[0], f[1], f[2])];
        if (tf == 0.0) continue;
        diagonal += tf;
        int beyond[3] = {i, j, k};
        beyond[a] += side == 0 ? -1 : 1;
        if (beyond[a] >= 0 && beyond[a] < c[a]) {
          entries.emplace_back(row, static_cast<Eigen::Index>(grid.index(beyond[0], beyond[1], beyond[2])), -tf);
        } else if (a == 2) {
          eq.rhs[row] += tf * (side == 0 ? inlet_pressure_Pa : outlet_pressure_Pa);
        }
      }
    }
    entries.emplace_back(row, row, diagonal);
  });
  eq.matrix.resize(n, n);
  eq.matrix.setFromTriplets(entries.begin(), entries.end());
  return eq;
}

void fill_cell_fields(const FluidGrid& grid, const Eigen::VectorXd& pressure_Pa, const FaceValues& face_flux_m3_s,
                      double inlet_pressure_Pa, double outlet_pressure_Pa, FlowField& field) {
  const std::size_t n = grid.size();
  const Eigen::Vector3i& c = grid.cells;
  const Eigen::Vector3d& h = grid.cell_m;
  const Eigen::Vector3d area = face_areas_m2(grid);
  field.pressure_Pa.assign(pressure_Pa.data(), pressure_Pa.data() + n);
  field.velocity_m_s.assign(n, Eigen::Vector3d::Zero());
  field.pressure_gradient_Pa_m.assign(n, Eigen::Vector3d::Zero());
  field.flow_rate_m3_s = 0.0;
  field.inflow_m3_s = 0.0;
  for_each_cell(grid, [&](int i, int j, int k) {
    const std::size_t me = grid.index(i, j, k);
    const int ijk[3] = {i, j, k};
    for (int a = 0; a < 3; ++a) {
      int lo[3] = {i, j, k}, hi[3] = {i, j, k};
      hi[a] += 1;
      const std::vector<double>& q = face_flux_m3_s[static_cast<std::size_t>(a)];
      const double q_lower = q[face_index(grid, a, lo[0], lo[1], lo[2])];
      const double q_upper = q[face_index(grid, a, hi[0], hi[1], hi[2])];
      field.velocity_m_s[me][a] = 0.5 * (q_lower + q_upper) / area[a];
      // The gradient across the cell, from the pressures beyond its faces: a neighbour a cell
      // away, a boundary pressure half a cell away, or (at a wall) the cell's own.
      double p_below = pressure_Pa[static_cast<Eigen::Index>(me)], p_above = p_below;
      double d_below = 0.0, d_above = 0.0;
      lo[a] -= 1;
      if (ijk[a] > 0) {
        p_below = pressure_Pa[static_cast<Eigen::Index>(grid.index(lo[0], lo[1], lo[2]))];
        d_below = h[a];
      } else if (a == 2) {
        p_below = inlet_pressure_Pa;
        d_below = 0.5 * h[a];
        field.inflow_m3_s += q_lower;
      }
      if (ijk[a] < c[a] - 1) {
        p_above = pressure_Pa[static_cast<Eigen::Index>(grid.index(hi[0], hi[1], hi[2]))];
        d_above = h[a];
      } else if (a == 2) {
        p_above = outlet_pressure_Pa;
        d_above = 0.5 * h[a];
        field.flow_rate_m3_s += q_upper;
      }
      field.pressure_gradient_Pa_m[me][a] = d_below + d_above > 0.0 ? (p_above - p_below) / (d_below + d_above) : 0.0;
    }
  });
}

std::vector<Eigen::Vector3d> fluid_forces_N(const FluidGrid& grid, const dem::Particles& p, DragLaw drag,
                                            const Fluid& fluid, const FlowField& field) {
  std::vector<Eigen::Vector3d> forces(p.size(), Eigen::Vector3d::Zero());
  for (std::size_t i = 0; i < p.size(); ++i) {
    const std::optional<std::size_t> cell = grid.cell_of(p.position_m[i]);
    if (!cell) continue;
    const double alpha = field.fluid_fraction[*cell];
    const Eigen::Vector3d w = field.velocity_m_s[*cell] / alpha - p.velocity_m_s[i];
    const double r = p.radius_m[i];
    forces[i] = drag_force_N(drag, fluid, alpha, 2.0 * r, w) - 4.0 / 3.0 * pi * r * r * r * field.pressure_gradient_Pa_m[*cell];
  }
  return forces;
}

CellExchange cell_exchange(const FluidGrid& grid, const dem::Particles& p, DragLaw drag, const Fluid& fluid,
                           const std::vector<double>& alpha, const std::vector<Eigen::Vector3d>& velocity) {
  CellExchange exchange;
  exchange.coefficient_kg_s.assign(grid.size(), 0.0);
  exchange.momentum_N.assign(grid.size(), Eigen::Vector3d::Zero());
  for (std::size_t i = 0; i < p.size(); ++i) {
    const std::optional<std::size_t> cell = grid.cell_of(p.position_m[i]);
    if (!cell) continue;
    const Eigen::Vector3d w = velocity[*cell] / alpha[*cell] - p.velocity_m_s[i];
    const double k = drag_exchange_kg_s(drag, fluid, alpha[*cell], 2.0 * p.radius_m[i], w.norm());
    exchange.coefficient_kg_s[*cell] += k;
    exchange.momentum_N[*cell] += k * p.velocity_m_s[i];
  }
  return exchange;
}

}  // namespace suffusion::cfd
