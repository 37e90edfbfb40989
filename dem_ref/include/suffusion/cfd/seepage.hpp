// The seepage model of the CFD-DEM (DESIGN §6: a Darcy-Forchheimer mode where the fluid's
// inertia is negligible, Re_p << 1 in the pores): the steady pressure field through the grains,
// which stand still on the fluid's time scale.
//
// In each cell the pressure gradient on the fluid balances the drag of the cell's spheres
// (thesis Eqs 2.4-2.5 without inertia and viscous stress):
//   -alpha_f grad p = (1 / V_c) sum_i f_d,i,   f_d,i = K_i w,   w = U / alpha_f,
// with U the superficial velocity and K_i the drag law's exchange coefficient at |w| (drag.hpp).
// So U = -c grad p with the cell conductance c = alpha_f^2 V_c / sum_i K_i, and div U = 0.
// K_i depends on |w| (the Forchheimer part of the laws): Picard iterations update it from the
// mean of the last two velocities until the flux changes by less than the tolerance.
//
// Finite volumes on the grid's cells: face conductances are the harmonic means of the two
// cells; the inlet and outlet are the bottom and top faces of the grid (flow along +z, thesis
// §3.2.1: upward), at given pressures; the lateral faces are walls (no flux). The grid covers
// the sample: a cell that holds no grain centre (a large pore) has no drag in this model and is
// given 100 times the largest conductance of the others (counted in empty_cells).
//
// The fluid's force on the grains and its reaction: flow_field.hpp.
#pragma once

#include <Eigen/Core>
#include <vector>

#include "suffusion/cfd/drag.hpp"
#include "suffusion/cfd/flow_field.hpp"

namespace suffusion::cfd {

struct SeepageSettings {
  DragLaw drag = DragLaw::gidaspow_lu;
  Fluid fluid;
  double inlet_pressure_Pa = 0.0;    // bottom face (z = origin)
  double outlet_pressure_Pa = 0.0;   // top face
  double min_fluid_fraction = 0.2;
  int smoothing_passes = 0;          // of the void fraction (fluid_grid.hpp)
  double tolerance = 1e-10;          // relative change of the outlet flux between Picard iterations
  int max_iterations = 200;
};

// Throws std::invalid_argument for a grid without grains, std::runtime_error when Picard does
// not converge. The iterations start from `start`'s velocities when given (the last field of a
// coupled run: the grains have hardly moved since, and two or three iterations do).
FlowField solve_seepage(const FluidGrid& grid, const dem::Particles& particles, const SeepageSettings& settings,
                        const FlowField* start = nullptr);

}  // namespace suffusion::cfd
