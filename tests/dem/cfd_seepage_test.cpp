// The fluid half of the CFD-DEM, its parts against closed forms (tolerances stated per test):
// - drag laws: Ergun's law summed over a cell is Ergun's bed equation; Wen-Yu and Di Felice
//   reduce to the single-sphere curves (Schiller-Naumann, Dallavalle) in free fluid and to
//   Stokes' 3 pi mu d w as Re_p -> 0; the Gidaspow-Lu weight is 1/2 at alpha_f = 0.8;
// - void fraction: the solid volume on the grid equals the spheres' (1e-12), a sphere on a cell
//   corner shares its volume among the 8 cells, volume outside the grid is reported;
// - seepage: through a uniform lattice the flow equals Ergun's equation (1e-8), through a
//   random packing Ergun's equation at its mean porosity (5 %), inflow equals outflow (1e-10),
//   and the fluid's force on the spheres equals the pressure drop times the area (1e-9).
// - coupling: a sphere settling in still water reaches the terminal velocity of its drag law;
//   a bed lifts off at its buoyant weight and Ergun's minimum fluidisation velocity.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "suffusion/cfd/drag.hpp"
#include "suffusion/cfd/fluid_grid.hpp"
#include "suffusion/cfd/seepage.hpp"
#include "suffusion/dem/system.hpp"
#include "packings.hpp"

namespace suffusion::cfd {
namespace {

constexpr double pi = 3.141592653589793238462643383279502884;
const Fluid water{};

// Ergun's bed equation: pressure drop per length at superficial velocity U.
double ergun_gradient(double alpha_f, double d, double U) {
  const double a_s = 1.0 - alpha_f;
  return 150.0 * a_s * a_s * water.viscosity_Pa_s * U / (alpha_f * alpha_f * alpha_f * d * d) +
         1.75 * a_s * water.density_kg_m3 * U * U / (alpha_f * alpha_f * alpha_f * d);
}

TEST(DragLaws, ErgunSummedOverACellIsErgunsBedEquation) {
  const double d = 1e-3;
  for (const double alpha : {0.35, 0.45, 0.6}) {
    for (const double U : {1e-5, 1e-3, 3e-2}) {
      // n spheres per volume: alpha_s / V_p; drag per fluid volume n f_d / alpha_f.
      const double n = (1.0 - alpha) / (pi / 6.0 * d * d * d);
      const double f = drag_force_N(DragLaw::ergun, water, alpha, d, Eigen::Vector3d(0, 0, U / alpha)).z();
      EXPECT_NEAR(n * f / alpha, ergun_gradient(alpha, d, U), 1e-12 * ergun_gradient(alpha, d, U));
    }
  }
}

TEST(DragLaws, FreeFluidLimitsAreTheSingleSphereCurves) {
  const double d = 1e-3;
  for (const double re : {0.1, 1.0, 50.0, 800.0, 5000.0}) {
    const double speed = re * water.viscosity_Pa_s / (water.density_kg_m3 * d);
    const double f = drag_force_N(DragLaw::wen_yu, water, 1.0, d, Eigen::Vector3d(speed, 0, 0)).x();
    const double schiller = std::max(24.0 / re * (1.0 + 0.15 * std::pow(re, 0.687)), 0.44);
    const double stokes_area = 0.5 * water.density_kg_m3 * pi * d * d / 4.0 * speed * speed;
    EXPECT_NEAR(f, schiller * stokes_area, 1e-12 * f) << re;
    const double g = drag_force_N(DragLaw::di_felice, water, 1.0, d, Eigen::Vector3d(speed, 0, 0)).x();
    const double dallavalle = std::pow(0.63 + 4.8 / std::sqrt(re), 2);
    EXPECT_NEAR(g, dallavalle * stokes_area, 1e-12 * g) << re;
  }
  // Stokes: 3 pi mu d w as Re_p -> 0, and no force at rest.
  const double slow = 1e-9;
  EXPECT_NEAR(drag_force_N(DragLaw::wen_yu, water, 1.0, d, Eigen::Vector3d(0, 0, slow)).z(),
              3.0 * pi * water.viscosity_Pa_s * d * slow, 1e-4 * 3.0 * pi * water.viscosity_Pa_s * d * slow);
  EXPECT_EQ(drag_force_N(DragLaw::gidaspow_lu, water, 0.4, d, Eigen::Vector3d::Zero()), Eigen::Vector3d::Zero());
}

TEST(DragLaws, GidaspowLuBlendsErgunIntoWenYuAtPointEight) {
  EXPECT_DOUBLE_EQ(gidaspow_lu_weight(0.8), 0.5);
  EXPECT_GT(gidaspow_lu_weight(0.5), 0.99);
  EXPECT_LT(gidaspow_lu_weight(0.95), 0.01);
  // The blend is continuous where the laws switch.
  const double below = drag_coefficient_times_reynolds(DragLaw::gidaspow_lu, 0.8 - 1e-9, 10.0);
  const double above = drag_coefficient_times_reynolds(DragLaw::gidaspow_lu, 0.8 + 1e-9, 10.0);
  EXPECT_NEAR(below, above, 1e-6 * below);
  EXPECT_THROW(drag_coefficient_times_reynolds(DragLaw::ergun, 0.0, 1.0), std::invalid_argument);
  EXPECT_THROW(drag_coefficient_times_reynolds(DragLaw::ergun, 1.2, 1.0), std::invalid_argument);
}

TEST(VoidFraction, ConservesSolidVolumeAndSharesSpheresAmongCells) {
  FluidGrid grid;
  grid.cell_m.setConstant(2e-3);
  grid.cells = {4, 4, 4};
  dem::Particles p;
  std::mt19937_64 random(3);
  std::uniform_real_distribution<double> where(1e-3, 7e-3);
  double volume = 0.0;
  for (int k = 0; k < 200; ++k) {
    const double r = 0.2e-3 + 0.1e-3 * (k % 3);
    p.add({where(random), where(random), where(random)}, r, 2650.0, dem::Grain::fine);
    volume += 4.0 / 3.0 * pi * r * r * r;
  }
  const VoidFraction v = void_fraction(grid, p);
  double on_grid = 0.0;
  for (const double s : v.solid_volume_m3) on_grid += s;
  EXPECT_NEAR(on_grid, volume, 1e-12 * volume);
  EXPECT_EQ(v.outside_volume_m3, 0.0);

  // One sphere on the corner of 8 cells: an eighth each (the 64 parts fall 8 to a cell to within 2).
  dem::Particles corner;
  corner.add({4e-3, 4e-3, 4e-3}, 0.9e-3, 2650.0, dem::Grain::coarse);
  const VoidFraction c = void_fraction(grid, corner);
  const double sphere = 4.0 / 3.0 * pi * std::pow(0.9e-3, 3);
  for (int i = 1; i <= 2; ++i) {
    for (int j = 1; j <= 2; ++j) {
      for (int k = 1; k <= 2; ++k) EXPECT_NEAR(c.solid_volume_m3[grid.index(i, j, k)], sphere / 8.0, 2.0 / 64.0 * sphere);
    }
  }
  // Half a sphere out of the grid is reported, not lost.
  dem::Particles edge;
  edge.add({4e-3, 4e-3, 0.0}, 0.5e-3, 2650.0, dem::Grain::fine);
  const VoidFraction e = void_fraction(grid, edge);
  const double half = 2.0 / 3.0 * pi * std::pow(0.5e-3, 3);
  EXPECT_NEAR(e.outside_volume_m3, half, 4.0 / 64.0 * 2.0 * half);
}

// Smoothing exchanges a sixth of each face's difference per pass: a single full cell gives a
// sixth to each of its 6 neighbours in one pass, and any number of passes keeps the total
// (1e-12) and every cell non-negative.
TEST(VoidFraction, SmoothingConservesTheSolidVolume) {
  FluidGrid grid;
  grid.cell_m.setConstant(2e-3);
  grid.cells = {3, 3, 3};
  dem::Particles p;
  p.add({3e-3, 3e-3, 3e-3}, 0.5e-3, 2650.0, dem::Grain::coarse);  // inside the centre cell
  const double sphere = 4.0 / 3.0 * pi * std::pow(0.5e-3, 3);
  const VoidFraction once = void_fraction(grid, p, 0.2, 1);
  EXPECT_NEAR(once.solid_volume_m3[grid.index(1, 1, 1)], 0.0, 1e-12 * sphere);
  for (const auto& n : {Eigen::Vector3i(0, 1, 1), Eigen::Vector3i(2, 1, 1), Eigen::Vector3i(1, 0, 1),
                        Eigen::Vector3i(1, 2, 1), Eigen::Vector3i(1, 1, 0), Eigen::Vector3i(1, 1, 2)}) {
    EXPECT_NEAR(once.solid_volume_m3[grid.index(n.x(), n.y(), n.z())], sphere / 6.0, 1e-12 * sphere);
  }
  const VoidFraction many = void_fraction(grid, p, 0.2, 25);
  double total = 0.0;
  for (const double s : many.solid_volume_m3) {
    EXPECT_GE(s, 0.0);
    total += s;
  }
  EXPECT_NEAR(total, sphere, 1e-12 * sphere);
}

TEST(VoidFraction, ClampsOverfullCellsAndCountsThem) {
  FluidGrid grid;
  grid.cell_m.setConstant(1e-3);
  grid.cells = {1, 1, 1};
  dem::Particles p;
  for (int k = 0; k < 3; ++k) p.add({0.5e-3, 0.5e-3, 0.5e-3}, 0.49e-3, 2650.0, dem::Grain::fine);  // overlapping
  const VoidFraction v = void_fraction(grid, p, 0.2);
  EXPECT_EQ(v.clamped_cells, 1u);
  EXPECT_EQ(v.fluid_fraction[0], 0.2);
}

TEST(Seepage, UniformLatticeFollowsErgunExactly) {
  const double d = 1e-3;
  FluidGrid grid;
  grid.cell_m.setConstant(3e-3);
  grid.cells = {2, 2, 4};
  const dem::Particles p = test::lattice({6, 6, 12}, d);
  const double alpha = 1.0 - pi / 6.0;
  const double length = 12e-3, area = 36e-6;
  for (const double drop : {1.0, 100.0, 5000.0}) {  // Pa: from Darcy into the Forchheimer range
    SeepageSettings s;
    s.drag = DragLaw::ergun;
    s.inlet_pressure_Pa = drop;
    const FlowField f = solve_seepage(grid, p, s);
    EXPECT_NEAR(f.fluid_fraction[0], alpha, 1e-12);
    const double U = f.flow_rate_m3_s / area;
    EXPECT_NEAR(ergun_gradient(alpha, d, U), drop / length, 1e-8 * drop / length) << drop;
    EXPECT_NEAR(f.inflow_m3_s, f.flow_rate_m3_s, 1e-10 * f.flow_rate_m3_s);
    // The spheres carry the whole pressure drop: sum of drag and pressure-gradient forces.
    double lift = 0.0;
    for (const Eigen::Vector3d& force : fluid_forces_N(grid, p, s.drag, s.fluid, f)) lift += force.z();
    EXPECT_NEAR(lift, drop * area, 1e-9 * drop * area) << drop;
  }
}

TEST(Seepage, RandomPackingFollowsErgunAtItsMeanPorosity) {
  const double d = 1e-3, side = 16e-3, height = 24e-3;
  FluidGrid grid;
  grid.cell_m.setConstant(4e-3);
  grid.cells = {4, 4, 6};
  const dem::Particles p = test::random_packing({side, side, height}, d, 0.30, 11);
  double solids = 0.0;
  for (const double r : p.radius_m) solids += 4.0 / 3.0 * pi * r * r * r;
  const double alpha = 1.0 - solids / (side * side * height);
  for (const double drop : {2.0, 200.0, 2000.0}) {
    SeepageSettings s;
    s.drag = DragLaw::ergun;
    s.inlet_pressure_Pa = drop;
    const FlowField f = solve_seepage(grid, p, s);
    const double U = f.flow_rate_m3_s / (side * side);
    const double re = water.density_kg_m3 * U * d / water.viscosity_Pa_s;
    EXPECT_NEAR(ergun_gradient(alpha, d, U) / (drop / height), 1.0, 0.05) << "drop " << drop << " Pa, Re " << re;
    std::printf("drop %g Pa: U %.4g m/s (Re %.3g), Ergun/actual %.4f, %d Picard iterations\n", drop, U, re,
                ergun_gradient(alpha, d, U) / (drop / height), f.iterations);
  }
}

}  // namespace
}  // namespace suffusion::cfd

namespace suffusion::cfd {
namespace {

// A sphere settling in still water, the drag applied through the DEM's external forces every
// step: its speed tends to the terminal speed at which drag and buoyancy carry its weight,
// found independently by bisection on the drag law (2 %; reached: 1e-12).
TEST(Coupling, SphereSettlesAtTheTerminalVelocityOfTheDragLaw) {
  const double d = 0.3e-3, density = 2650.0, g = 9.81;
  for (const DragLaw law : {DragLaw::wen_yu, DragLaw::di_felice}) {
    const double volume = pi / 6.0 * d * d * d;
    const double weight = (density - water.density_kg_m3) * volume * g;
    double low = 0.0, high = 1.0;
    for (int k = 0; k < 200; ++k) {
      const double mid = 0.5 * (low + high);
      (drag_force_N(law, water, 1.0, d, Eigen::Vector3d(0, 0, mid)).z() < weight ? low : high) = mid;
    }
    const double terminal = 0.5 * (low + high);

    dem::Particles p;
    p.add(Eigen::Vector3d::Zero(), 0.5 * d, density, dem::Grain::fine);
    dem::DemSettings settings;
    settings.time_step_s = 8e-7;
    settings.gravity_m_s2 = {0.0, 0.0, -g};
    dem::DemSystem system(p, {}, dem::Material{}, dem::Material{}, settings);
    for (long step = 0; step < 250000; ++step) {  // 0.2 s, 15 relaxation times
      dem::Particles& s = system.particles();
      // Buoyancy is the pressure-gradient force of the hydrostatic pressure (Eq 2.7).
      s.external_force_N[0] = drag_force_N(law, water, 1.0, d, -s.velocity_m_s[0]) +
                              Eigen::Vector3d(0.0, 0.0, water.density_kg_m3 * volume * g);
      system.step();
    }
    const double speed = -system.particles().velocity_m_s[0].z();
    EXPECT_NEAR(speed, terminal, 0.02 * terminal) << drag_law_name(law);
    std::printf("%s: terminal %.6g m/s, DEM %.6g m/s (%.2g)\n", drag_law_name(law), terminal, speed,
                speed / terminal - 1.0);
  }
}

}  // namespace
}  // namespace suffusion::cfd

namespace suffusion::cfd {
namespace {

// Minimum fluidisation: a bed of 1 mm spheres settled under gravity between smooth walls, the
// upward flow raised step by step (seepage every 50 DEM steps). The bed lifts off its floor
// (the floor's load falls below 5 % of the bed's buoyant weight) when the pressure drop carries
// that weight, Delta p A = (rho_s - rho_f) g V_s, and the superficial velocity then is Ergun's
// U_mf at the bed's porosity: 150 (1 - e) mu U / (e^3 d^2) + 1.75 rho U^2 / (e^3 d) =
// (rho_s - rho_f) g (10 %).
TEST(Coupling, BedFluidisesAtErgunsMinimumFluidisationVelocity) {
  const double d = 1e-3, rho_s = 2650.0, g = 9.81, side = 8e-3;
  dem::Particles p;
  std::mt19937_64 random(5);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  while (p.size() < 600) {  // dilute random placement in a tall box, then settling
    const Eigen::Vector3d x(0.5 * d + (side - d) * unit(random), 0.5 * d + (side - d) * unit(random),
                            0.5 * d + 40e-3 * unit(random));
    bool free = true;
    for (std::size_t j = 0; j < p.size() && free; ++j) free = (x - p.position_m[j]).squaredNorm() >= d * d;
    if (free) p.add(x, 0.5 * d, rho_s, dem::Grain::coarse);
  }
  std::vector<dem::PlaneWall> walls(5);
  for (int a = 0; a < 2; ++a) {
    walls[static_cast<std::size_t>(2 * a)].normal = Eigen::Vector3d::Unit(a);
    walls[static_cast<std::size_t>(2 * a + 1)].normal = -Eigen::Vector3d::Unit(a);
    walls[static_cast<std::size_t>(2 * a + 1)].point_m = side * Eigen::Vector3d::Unit(a);
  }
  walls[4].normal = Eigen::Vector3d::UnitZ();
  dem::Material grain, smooth;
  smooth.friction = 0.0;
  smooth.rolling_friction = 0.0;
  dem::DemSettings settings;
  settings.time_step_s = 2e-6;
  settings.gravity_m_s2 = {0.0, 0.0, -g};
  dem::DemSystem system(p, walls, grain, smooth, settings);
  system.run(150000);  // 0.3 s: settled
  const auto bed_top = [&] {
    double top = 0.0;
    for (const Eigen::Vector3d& x : system.particles().position_m) top = std::max(top, x.z());
    return top + 0.5 * d;
  };
  // The bed's height for its porosity: twice the centres' mean height (exact for a uniform bed;
  // the highest sphere overstates it, the loose top layer being thinner than the rest).
  double mean_z = 0.0;
  for (const Eigen::Vector3d& x : system.particles().position_m) mean_z += x.z() / 600.0;
  const double height = bed_top();
  const double solids = 600.0 * pi / 6.0 * d * d * d;
  const double porosity = 1.0 - solids / (side * side * 2.0 * mean_z);
  // Ergun's U_mf at that porosity (the root of a quadratic).
  const double a = 1.75 * water.density_kg_m3 / (porosity * porosity * porosity * d);
  const double b = 150.0 * (1.0 - porosity) * water.viscosity_Pa_s / (porosity * porosity * porosity * d * d);
  const double c = -(rho_s - water.density_kg_m3) * g;
  const double ergun_mf = (-b + std::sqrt(b * b - 4.0 * a * c)) / (2.0 * a);
  const double weight_drop = (rho_s - water.density_kg_m3) * g * solids / (side * side);

  // The grid spans the bed and 3 mm above it (empty cells conduct freely); the pressure drop
  // rises by 2 % of the bed's buoyant weight every 1000 steps from 60 %, and the floor's load
  // is the mean over each level's 20 fluid steps.
  FluidGrid grid = FluidGrid::covering(Eigen::Vector3d::Zero(), Eigen::Vector3d(side, side, height + 3e-3), 2e-3);
  SeepageSettings s;
  s.drag = DragLaw::ergun;
  double lift_drop = NAN, lift_velocity = NAN;
  for (int k = 0; k < 40 && std::isnan(lift_drop); ++k) {
    s.inlet_pressure_Pa = (0.6 + 0.02 * k) * weight_drop;
    double floor_load = 0.0, velocity = 0.0;
    for (int n = 0; n < 20; ++n) {
      const FlowField field = solve_seepage(grid, system.particles(), s);
      const std::vector<Eigen::Vector3d> forces = fluid_forces_N(grid, system.particles(), s.drag, s.fluid, field);
      dem::Particles& q = system.particles();
      for (std::size_t i = 0; i < q.size(); ++i) {
        q.external_force_N[i] = forces[i] + Eigen::Vector3d(0.0, 0.0, water.density_kg_m3 * g * pi / 6.0 * d * d * d);
      }
      system.run(50);
      floor_load += system.walls()[4].normal_force_N / (side * side) / 20.0;
      velocity += field.flow_rate_m3_s / (side * side) / 20.0;
    }
    if (floor_load < 0.05 * weight_drop) {
      lift_drop = s.inlet_pressure_Pa;
      lift_velocity = velocity;
    }
  }
  ASSERT_FALSE(std::isnan(lift_drop)) << "the bed never lifted";
  EXPECT_NEAR(lift_drop / weight_drop, 1.0, 0.1);
  EXPECT_NEAR(lift_velocity / ergun_mf, 1.0, 0.1);
  std::printf("bed porosity %.3f, height %.2f mm: lifts at %.3f of its buoyant weight, U %.4g m/s vs Ergun U_mf %.4g\n",
              porosity, 1e3 * height, lift_drop / weight_drop, lift_velocity, ergun_mf);
}

}  // namespace
}  // namespace suffusion::cfd
