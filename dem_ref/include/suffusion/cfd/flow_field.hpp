// What both fluid models of the CFD-DEM deliver (seepage.hpp, navier_stokes.hpp), and the
// staggered (MAC) faces they share.
//
// Faces: the faces normal to axis a are numbered like cells with one more along a (face
// (i, j, k) of axis a is the lower face of cell (i, j, k)). The flow is upward, along +z
// (thesis §3.2.1): the bottom faces of the grid are the inlet, the top faces the outlet, both
// at given pressures; the lateral faces are walls.
//
// A cell's superficial velocity U is the mean of its two face velocities per axis, and the
// fluid's force on sphere i in it is its drag plus the pressure-gradient force (Eqs 2.6-2.8):
//   f_i = K_i (U / alpha_f - v_i) - V_i grad p,
// K_i the drag law's exchange coefficient (drag.hpp). Its reaction on the fluid is the drag's
// only: the fluid's -alpha_f grad p and the grains' -V grad p make the mixture's -grad p (CFD-DEM
// "model A").
#pragma once

#include <Eigen/Core>
#include <Eigen/SparseCore>
#include <array>
#include <cstddef>
#include <vector>

#include "suffusion/cfd/drag.hpp"
#include "suffusion/cfd/fluid_grid.hpp"

namespace suffusion::cfd {

struct FlowField {
  std::vector<double> pressure_Pa;                  // per cell centre
  std::vector<Eigen::Vector3d> velocity_m_s;        // superficial U per cell
  std::vector<Eigen::Vector3d> pressure_gradient_Pa_m;
  std::vector<double> fluid_fraction;
  double flow_rate_m3_s = 0.0;                      // through the outlet
  double inflow_m3_s = 0.0;                         // through the inlet
  int iterations = 0;                               // Picard iterations (seepage) or sub-steps (Navier-Stokes)
  std::size_t clamped_cells = 0;
  std::size_t empty_cells = 0;                      // cells that hold no grain centre
};

// Values on the faces of each axis.
using FaceValues = std::array<std::vector<double>, 3>;

std::size_t face_count(const FluidGrid& grid, int axis);
std::size_t face_index(const FluidGrid& grid, int axis, int i, int j, int k);
FaceValues zero_faces(const FluidGrid& grid);
// Calls visit(axis, i, j, k, index) for every face of every axis, in the faces' numbering.
template <class Visit>
void for_each_face(const FluidGrid& grid, Visit&& visit) {
  for (int a = 0; a < 3; ++a) {
    Eigen::Vector3i extent = grid.cells;
    extent[a] += 1;
    for (int k = 0; k < extent.z(); ++k) {
      for (int j = 0; j < extent.y(); ++j) {
        for (int i = 0; i < extent.x(); ++i) visit(a, i, j, k, face_index(grid, a, i, j, k));
      }
    }
  }
}

// Face areas normal to x, y, z.
Eigen::Vector3d face_areas_m2(const FluidGrid& grid);

// The finite-volume pressure equation sum_faces T_f (p_cell - p_beyond) = source_cell, with T_f
// the transmissibility [m^3/(Pa s)] of every face (zero on walls; on the inlet and outlet faces
// the boundary pressure lies beyond it) and source the cell's net outflow not driven by
// pressure, with its sign reversed. Symmetric positive definite while one boundary face conducts.
struct PressureEquation {
  Eigen::SparseMatrix<double> matrix;
  Eigen::VectorXd rhs;
};
PressureEquation pressure_equation(const FluidGrid& grid, const FaceValues& transmissibility, double inlet_pressure_Pa,
                                   double outlet_pressure_Pa, const std::vector<double>& source_m3_s = {});

// Fills the pressures, the cells' velocities and pressure gradients and the flow rates of
// `field` from the faces' volume fluxes [m^3/s, +axis positive].
void fill_cell_fields(const FluidGrid& grid, const Eigen::VectorXd& pressure_Pa, const FaceValues& face_flux_m3_s,
                      double inlet_pressure_Pa, double outlet_pressure_Pa, FlowField& field);

// The fluid's force on each sphere (drag + pressure gradient); spheres outside the grid get none.
std::vector<Eigen::Vector3d> fluid_forces_N(const FluidGrid& grid, const dem::Particles& particles, DragLaw drag,
                                            const Fluid& fluid, const FlowField& field);

// Per cell: sum_i K_i of its spheres at the cells' interstitial speeds |U| / alpha_f, and
// (if wanted) sum_i K_i v_i.
struct CellExchange {
  std::vector<double> coefficient_kg_s;
  std::vector<Eigen::Vector3d> momentum_N;
};
CellExchange cell_exchange(const FluidGrid& grid, const dem::Particles& particles, DragLaw drag, const Fluid& fluid,
                           const std::vector<double>& fluid_fraction,
                           const std::vector<Eigen::Vector3d>& superficial_velocity_m_s);

}  // namespace suffusion::cfd
