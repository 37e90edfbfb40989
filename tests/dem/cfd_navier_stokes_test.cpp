// The volume-averaged Navier-Stokes model against closed forms and the seepage model
// (tolerances stated per test):
// - a square duct without grains: the steady flow rate of the series solution for laminar flow
//   in a rectangular duct (White, Viscous Fluid Flow, Eq 3.48), 3 % at 12 cells across, and
//   converging
//   to second order in the cell size; fluid mass conserved on every cell (1e-10);
// - the start-up of flow through a uniform lattice: U(t) = U_inf (1 - exp(-t / tau)),
//   tau = rho alpha_f / beta, 1 %, and the same steady flow (1e-8) with drag time steps of
//   10 tau (the semi-implicit drag);
// - steady flow through a uniform lattice and a random packing: the seepage model's flux, less
//   the no-slip walls' shear (which the seepage model has not; creeping flow 1 %, Forchheimer
//   range reported), and the fluid force on the grains equals the pressure drop times the area
//   (the momentum exchange balance) within the walls' shear (1 %).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "packings.hpp"
#include "suffusion/cfd/navier_stokes.hpp"
#include "suffusion/cfd/seepage.hpp"

namespace suffusion::cfd {
namespace {

constexpr double pi = 3.141592653589793238462643383279502884;

// Laminar flow rate through a duct of half-widths b, c under the gradient G (White Eq 3.48).
double duct_flow_rate(double b, double c, double gradient, double mu) {
  double sum = 0.0;
  for (int i = 1; i < 200; i += 2) sum += std::tanh(i * pi * b / (2.0 * c)) / std::pow(i, 5);
  return 4.0 * b * c * c * c * gradient / (3.0 * mu) * (1.0 - 192.0 * c / (pi * pi * pi * pi * pi * b) * sum);
}

// Runs the flow `steps` times dt; returns the last field.
FlowField run(NavierStokesFlow& flow, const FluidGrid& grid, const dem::Particles& p, double dt, int steps) {
  FlowField field;
  for (int n = 0; n < steps; ++n) field = flow.advance(grid, p, dt);
  return field;
}

// Largest net outflow of a cell over the flow rate: div(alpha_f u) = 0 on every cell.
double worst_cell_imbalance(const FluidGrid& grid, const NavierStokesFlow& flow, const FlowField& field) {
  const Eigen::Vector3d area = face_areas_m2(grid);
  const FaceValues& u = flow.face_velocity_m_s();
  double worst = 0.0;
  for (int k = 0; k < grid.cells.z(); ++k) {
    for (int j = 0; j < grid.cells.y(); ++j) {
      for (int i = 0; i < grid.cells.x(); ++i) {
        const std::size_t c = grid.index(i, j, k);
        // Within a cell alpha_f is the cell's on every face only if its neighbours match; the
        // net flux uses the face fractions the solver uses: the mean of the two cells.
        double net = 0.0;
        for (int a = 0; a < 3; ++a) {
          int lo[3] = {i, j, k}, hi[3] = {i, j, k}, below[3] = {i, j, k}, above[3] = {i, j, k};
          hi[a] += 1;
          below[a] -= 1;
          above[a] += 1;
          auto face_alpha = [&](const int* other) {
            if (other[a] < 0 || other[a] >= grid.cells[a]) return field.fluid_fraction[c];
            return 0.5 * (field.fluid_fraction[c] + field.fluid_fraction[grid.index(other[0], other[1], other[2])]);
          };
          const std::vector<double>& ua = u[static_cast<std::size_t>(a)];
          net += area[a] * (face_alpha(above) * ua[face_index(grid, a, hi[0], hi[1], hi[2])] -
                            face_alpha(below) * ua[face_index(grid, a, lo[0], lo[1], lo[2])]);
        }
        worst = std::max(worst, std::fabs(net));
      }
    }
  }
  return worst / std::fabs(field.flow_rate_m3_s);
}

TEST(NavierStokes, SquareDuctCarriesTheLaminarFlowRateToSecondOrder) {
  // A 12 mm square duct, 6 and 12 cells across, 4 of 1 mm along; a viscous fluid so that it
  // settles within 2.25 s, 1.6 viscous times a^2 rho / mu (the slowest mode decays as exp(-20) per
  // viscous time). Measured: 10.3 % and 2.6 % above the series, 0.67 % at 24 cells.
  NavierStokesSettings s;
  s.fluid = {1000.0, 0.1};
  const double drop = 2.0, length = 4e-3, side = 12e-3;
  s.inlet_pressure_Pa = drop;
  const double expected = duct_flow_rate(0.5 * side, 0.5 * side, drop / length, s.fluid.viscosity_Pa_s);
  double error[2] = {0.0, 0.0};
  for (int refinement = 0; refinement < 2; ++refinement) {
    const int across = 6 << refinement;
    FluidGrid grid;
    grid.cell_m = {side / across, side / across, 1e-3};
    grid.cells = {across, across, 4};
    NavierStokesFlow flow(grid, s);
    const dem::Particles none;
    const FlowField field = run(flow, grid, none, 0.05, 45);
    error[refinement] = field.flow_rate_m3_s / expected - 1.0;
    std::printf("duct, %d cells across: Q / series - 1 = %.4f (%d sub-steps per step)\n", across, error[refinement],
                field.iterations);
    EXPECT_NEAR(field.inflow_m3_s, field.flow_rate_m3_s, 1e-10 * field.flow_rate_m3_s);
    EXPECT_LT(worst_cell_imbalance(grid, flow, field), 1e-10);
  }
  EXPECT_LT(std::fabs(error[1]), 0.03);
  EXPECT_NEAR(std::log2(error[0] / error[1]), 2.0, 0.2);  // second order
}

TEST(NavierStokes, FlowThroughALatticeStartsUpAtTheDragTimeScale) {
  // Touching 0.3 mm spheres, creeping flow: the fluid accelerates as rho alpha_f dU/dt =
  // alpha_f G - beta U / alpha_f... in the uniform column, U = U_inf (1 - exp(-t / tau)).
  const double d = 0.3e-3;
  FluidGrid grid;
  grid.cell_m.setConstant(3 * d);
  grid.cells = {2, 2, 4};
  const dem::Particles p = test::lattice({6, 6, 12}, d);
  NavierStokesSettings s;
  s.drag = DragLaw::ergun;
  s.inlet_pressure_Pa = 0.01;
  SeepageSettings seepage;
  seepage.drag = s.drag;
  seepage.inlet_pressure_Pa = s.inlet_pressure_Pa;
  const double steady = solve_seepage(grid, p, seepage).flow_rate_m3_s;
  const double alpha = 1.0 - pi / 6.0;
  // tau = rho alpha_f / beta, beta = sum K / V from Ergun's law in the creeping limit.
  const double beta = 27.0 * drag_exchange_kg_s(s.drag, s.fluid, alpha, d, 0.0) / grid.cell_volume_m3();
  const double tau = s.fluid.density_kg_m3 * alpha / beta;
  NavierStokesFlow flow(grid, s);
  const double dt = tau / 100.0;
  double t = 0.0;
  for (const double until : {tau, 2.0 * tau, 5.0 * tau}) {
    FlowField field;
    while (t < until - 0.5 * dt) {
      field = flow.advance(grid, p, dt);
      t += dt;
    }
    const double expected = steady * (1.0 - std::exp(-t / tau));
    EXPECT_NEAR(field.flow_rate_m3_s / expected, 1.0, 0.01) << "t / tau = " << t / tau;
  }
  // Steady after 20 tau; its flux is the seepage model's less the no-slip walls' shear (0.24 %
  // here: the walls' share of the resistance, about perimeter x 2 mu / (h / 2) over area x beta).
  const FlowField settled = run(flow, grid, p, dt, 1500);
  EXPECT_NEAR(settled.flow_rate_m3_s / steady, 1.0, 0.005);
  // Drag steps of 10 tau, far beyond the explicit drag's limit tau: stable, and the same steady flow.
  NavierStokesFlow coarse(grid, s);
  // (the fine run is exp(-20) = 2e-9 short of steady).
  EXPECT_NEAR(run(coarse, grid, p, 10.0 * tau, 20).flow_rate_m3_s / settled.flow_rate_m3_s, 1.0, 1e-8);
}

// Steady flow through `p` by both models at each pressure drop: the flux ratio, and the fluid's
// force on the grains against drop x area.
void compare_with_seepage(const FluidGrid& grid, const dem::Particles& p, const std::vector<double>& drops,
                          double creeping_tolerance) {
  const Eigen::Vector3d size = grid.cell_m.cwiseProduct(grid.cells.cast<double>());
  const double area = size.x() * size.y();
  for (const double drop : drops) {
    SeepageSettings seepage;
    seepage.drag = DragLaw::ergun;
    seepage.inlet_pressure_Pa = drop;
    const FlowField darcy = solve_seepage(grid, p, seepage);
    NavierStokesSettings s;
    s.drag = seepage.drag;
    s.inlet_pressure_Pa = drop;
    NavierStokesFlow flow(grid, s);
    const FlowField field = run(flow, grid, p, 2e-3, 300);
    const double ratio = field.flow_rate_m3_s / darcy.flow_rate_m3_s;
    const double U = field.flow_rate_m3_s / area;
    const double re = s.fluid.density_kg_m3 * U * 2.0 * p.radius_m[0] / s.fluid.viscosity_Pa_s;
    double lift = 0.0;
    for (const Eigen::Vector3d& f : fluid_forces_N(grid, p, s.drag, s.fluid, field)) lift += f.z();
    std::printf("drop %6g Pa, Re_p %.3g: Navier-Stokes / seepage flux %.5f, grains' load / (drop x area) %.5f\n", drop,
                re, ratio, lift / (drop * area));
    if (re < 5.0) {
      EXPECT_NEAR(ratio, 1.0, creeping_tolerance) << drop;
    }
    EXPECT_LT(ratio, 1.0) << "the walls' shear and the fluid's inertia only slow the flow";
    EXPECT_NEAR(lift / (drop * area), 1.0, 0.01) << drop;
    EXPECT_NEAR(field.inflow_m3_s, field.flow_rate_m3_s, 1e-10 * field.flow_rate_m3_s);
    EXPECT_LT(worst_cell_imbalance(grid, flow, field), 1e-10);
  }
}

TEST(NavierStokes, SteadyFlowThroughALatticeIsTheSeepageFlow) {
  FluidGrid grid;
  grid.cell_m.setConstant(3e-3);
  grid.cells = {2, 2, 4};
  compare_with_seepage(grid, test::lattice({6, 6, 12}, 1e-3), {1.0, 100.0, 5000.0}, 0.01);
}

TEST(NavierStokes, SteadyFlowThroughARandomPackingIsCloseToTheSeepageFlow) {
  FluidGrid grid;
  grid.cell_m.setConstant(4e-3);
  grid.cells = {4, 4, 6};
  compare_with_seepage(grid, test::random_packing({16e-3, 16e-3, 24e-3}, 1e-3, 0.30, 11), {2.0, 200.0, 2000.0}, 0.01);
}

TEST(NavierStokes, RefusesAChangedGridAndBadSettings) {
  FluidGrid grid;
  grid.cells = {2, 2, 2};
  NavierStokesFlow flow(grid, {});
  FluidGrid other = grid;
  other.cells = {2, 2, 3};
  const dem::Particles none;
  EXPECT_THROW(flow.advance(other, none, 1e-3), std::invalid_argument);
  EXPECT_THROW(flow.advance(grid, none, 0.0), std::invalid_argument);
  NavierStokesSettings bad;
  bad.max_courant = 2.0;
  EXPECT_THROW(NavierStokesFlow(grid, bad), std::invalid_argument);
}

}  // namespace
}  // namespace suffusion::cfd
