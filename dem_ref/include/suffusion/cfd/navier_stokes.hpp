// The volume-averaged incompressible Navier-Stokes model of the CFD-DEM (thesis Eqs 2.3-2.5,
// CFD-DEM "model A"), for scenes where the fluid's inertia or free fluid matters:
//   d(alpha_f)/dt + div(alpha_f u) = 0,
//   rho alpha_f (du/dt + u . grad u) = -alpha_f grad p + mu alpha_f lap u - beta (u - v_bar),
// u the interstitial velocity, p the excess pore pressure (the hydrostatic part balances the
// fluid's weight; the grains carry its buoyancy), beta = sum_i K_i / V_c the momentum-exchange
// coefficient of the cell's spheres (drag.hpp) and v_bar their K-weighted mean velocity. The
// viscous stress is mu alpha_f lap u: the terms in grad alpha_f are dropped (they are of the
// order of the cell-to-cell scatter of alpha_f, and the drag outweighs the viscous stress in the
// bed by about (cell / grain)^2 150 (1 - alpha_f)^2 / alpha_f^2).
//
// Staggered (MAC) grid on the cells of the seepage model (flow_field.hpp): u normal to each face,
// p at the centres. One step of length dt, the grains held:
// 1. predictor: (rho alpha_f / dt + beta_f) u* = rho alpha_f u^n / dt - rho alpha_f (u.grad u)^n
//    + mu alpha_f lap u^n + beta_f v_bar_f. Drag implicit ("semi-implicit momentum exchange"):
//    stable however dense the bed, where the explicit drag's step limit rho alpha_f / beta falls
//    below a microsecond; convection first-order upwind and viscosity explicit;
// 2. projection: u = u* - D_f grad p with D_f = alpha_f / (rho alpha_f / dt + beta_f), and
//    div(alpha_f u) = -d(alpha_f)/dt gives one symmetric pressure equation (sparse LDLT, pattern
//    analysed once). In a dense bed D_f -> alpha_f / beta_f and the flux alpha_f u -> -alpha_f^2 /
//    beta_f grad p: the seepage model's Darcy flux.
// Face values: alpha_f is the mean of the two cells; the drag resistance beta / alpha_f^2 of a
// face is the mean of the two cells' (the series resistance of two half cells, as the seepage
// model's harmonic conductances), so that in creeping flow both models give the same steady flux.
//
// Boundaries: the inlet (bottom) and outlet (top) at given pressures, zero normal gradient of
// the velocity there; the lateral faces no-slip walls. Sub-steps keep the explicit terms stable:
// the convective Courant number and the viscous number mu dt sum(2/h^2) / rho at most 1/2.
// The void fraction's rate d(alpha_f)/dt is optional (off by default): with void fractions
// per cell, a grain crossing a face changes alpha_f by jumps that drive spurious pressure pulses
// (a known instability of unresolved CFD-DEM); off, the fluid a moving grain displaces is
// neglected, which for suffusion's slow fines is a tiny flux.
#pragma once

#include <Eigen/Core>
#include <Eigen/SparseCholesky>
#include <vector>

#include "suffusion/cfd/drag.hpp"
#include "suffusion/cfd/flow_field.hpp"

namespace suffusion::cfd {

struct NavierStokesSettings {
  DragLaw drag = DragLaw::gidaspow_lu;
  Fluid fluid;
  double inlet_pressure_Pa = 0.0;    // bottom faces (z = origin), excess pressure
  double outlet_pressure_Pa = 0.0;   // top faces
  double min_fluid_fraction = 0.2;
  int smoothing_passes = 0;          // of the void fraction (fluid_grid.hpp)
  bool void_fraction_rate = false;   // d(alpha_f)/dt in the continuity equation
  double max_courant = 0.5;          // of the explicit terms, per sub-step
};

class NavierStokesFlow {
 public:
  // The fluid at rest on `grid`; the grid's cell count is kept for the flow's life.
  NavierStokesFlow(const FluidGrid& grid, const NavierStokesSettings& settings);

  // Advances by dt_s through the grains as they are now (positions and velocities held over
  // the step). `grid` may have moved or been resized (servoed walls) but keeps the cell count.
  const FlowField& advance(const FluidGrid& grid, const dem::Particles& particles, double dt_s);

  void set_pressures(double inlet_Pa, double outlet_Pa);
  const FlowField& field() const { return field_; }
  // Interstitial velocities on the faces (flow_field.hpp numbering).
  const FaceValues& face_velocity_m_s() const { return velocity_; }

 private:
  void sub_step(const FluidGrid& grid, const FaceValues& alpha, const FaceValues& beta, const FaceValues& beta_v,
                const std::vector<double>& alpha_rate, double dt_s);

  NavierStokesSettings settings_;
  Eigen::Vector3i cells_;
  FaceValues velocity_;               // interstitial, normal to the faces
  std::vector<double> fluid_fraction_;  // of the last step (for its rate)
  FlowField field_;
  Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>> solver_;
  bool pattern_analysed_ = false;
};

}  // namespace suffusion::cfd
