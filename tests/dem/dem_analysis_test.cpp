// The DEM analysis (suffusion/dem/analysis.hpp) against analytic cases, each with its stated
// tolerance: a periodic simple cubic lattice (Z = 6, isotropic fabric, stress F_n / a^2),
// columns and tilted chains of spheres (alpha = 2, beta = the chain's angle from z), a y-z grid
// with stiffer z contacts (alpha_n from the Hertz forces, the strong chains), a coarse/fine
// cluster with counted contacts (Z by type, connectivity, rattlers), layer void ratios against
// spherical caps, Eqs 4.1-4.3 against their definitions, the contact list against the force
// loop, and a packing compressed between six walls and settled, whose contact stress equals
// the wall stresses.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <random>

#include "suffusion/dem/analysis.hpp"
#include "suffusion/dem/cuboid_sample.hpp"
#include "suffusion/dem/system.hpp"

namespace suffusion::dem {
namespace {

constexpr double pi = 3.141592653589793238462643383279502884;
constexpr double density = 2650.0;  // kg/m^3

Material material() {
  Material m;  // E 1e8 Pa, nu 0.3, mu 0.5, e 0.3, mu_r 0.1
  return m;
}

DemSettings settings(double dt_s) {
  DemSettings s;
  s.time_step_s = dt_s;
  return s;
}

// Hertz normal force of a static contact, 4/3 E* sqrt(R*) delta^(3/2), E* = E / (2 (1 - nu^2))
// for two spheres of one material.
double hertz_force_N(double effective_radius_m, double overlap_m) {
  const Material m = material();
  const double e_star = m.young_modulus_Pa / (2.0 * (1.0 - m.poisson_ratio * m.poisson_ratio));
  return 4.0 / 3.0 * e_star * std::sqrt(effective_radius_m) * std::pow(overlap_m, 1.5);
}

// A periodic simple cubic lattice of 4 x 4 x 4 equal spheres (r = 0.5 mm) at pitch a = 2 r - delta.
TEST(DemAnalysis, SimpleCubicLatticeHasZ6IsotropicFabricAndStressFOverA2) {
  const double r = 0.5e-3, delta = 1e-6, a = 2 * r - delta;
  Particles p;
  for (int k = 0; k < 64; ++k) p.add({(k % 4 + 0.5) * a, (k / 4 % 4 + 0.5) * a, (k / 16 + 0.5) * a}, r, density, Grain::coarse);
  DemSettings s = settings(1e-6);
  s.periodic.upper_m = Eigen::Vector3d::Constant(4 * a);
  s.periodic.periodic = {true, true, true};
  const DemSystem system(p, {}, material(), material(), s);
  const ContactList contacts = system.contact_list();
  ASSERT_EQ(contacts.spheres.size(), 192u);  // 3 per sphere
  EXPECT_TRUE(contacts.walls.empty());
  const CoordinationNumber z = coordination_number(system.particles(), contacts.spheres);
  EXPECT_DOUBLE_EQ(z.total, 6.0);
  EXPECT_DOUBLE_EQ(z.coarse_coarse, 6.0);
  EXPECT_DOUBLE_EQ(coordination_number(system.particles(), contacts.spheres, true).total, 6.0);
  // Isotropic by symmetry: Phi = I/3, invariant 0, alpha 0 (to rounding, 1e-12).
  const Fabric fabric = contact_fabric(contacts.spheres);
  EXPECT_LT((fabric.tensor - Eigen::Matrix3d::Identity() / 3.0).cwiseAbs().maxCoeff(), 1e-12);
  EXPECT_LT(fabric.deviatoric_invariant, 1e-12);
  EXPECT_LT(fabric.plane.alpha, 1e-12);
  EXPECT_LT(normal_force_fabric(contacts.spheres).plane.alpha, 1e-12);
  // sigma = (1/V) sum f l: N contacts along each axis, each F a, V = N a^3: F / a^2 on the
  // diagonal (1e-12 relative), nothing off it.
  const double expected = hertz_force_N(0.5 * r, delta) / (a * a);
  const Eigen::Matrix3d sigma = contact_stress_Pa(contacts, std::pow(4 * a, 3));
  for (int d = 0; d < 3; ++d) EXPECT_NEAR(sigma(d, d) / expected, 1.0, 1e-12) << "axis " << d;
  EXPECT_LT((sigma - sigma.diagonal().asDiagonal().toDenseMatrix()).cwiseAbs().maxCoeff(), 1e-12 * expected);
}

// Columns along z (periodic, 3 x 3 columns of 4 spheres, 1.5 diameters apart sideways): all
// normals along z, so Phi = diag(0, 0, 1), invariant 1, and Eq 3.3 gives alpha = 2 (a delta
// at phi = 0: integral E cos 2 phi = 1), beta = 0 (phi from +z). 1e-12.
TEST(DemAnalysis, ContactsAlongZGiveAlpha2AndBeta0) {
  const double r = 0.5e-3, a = 2 * r - 1e-6, side = 3 * r;
  Particles p;
  for (int k = 0; k < 36; ++k) p.add({(k % 3 + 0.5) * side, (k / 3 % 3 + 0.5) * side, (k / 9 + 0.5) * a}, r, density, Grain::coarse);
  DemSettings s = settings(1e-6);
  s.periodic.upper_m = {3 * side, 3 * side, 4 * a};
  s.periodic.periodic = {true, true, true};
  const DemSystem system(p, {}, material(), material(), s);
  const ContactList contacts = system.contact_list();
  ASSERT_EQ(contacts.spheres.size(), 36u);
  EXPECT_DOUBLE_EQ(coordination_number(system.particles(), contacts.spheres).total, 2.0);
  const Fabric fabric = contact_fabric(contacts.spheres);
  EXPECT_LT((fabric.tensor - Eigen::Vector3d::UnitZ().asDiagonal().toDenseMatrix()).cwiseAbs().maxCoeff(), 1e-12);
  EXPECT_NEAR(fabric.deviatoric_invariant, 1.0, 1e-12);
  EXPECT_NEAR(fabric.plane.alpha, 2.0, 1e-12);
  EXPECT_NEAR(fabric.plane.beta_deg, 0.0, 1e-9);
}

// A chain of 5 spheres along (0, sin phi0, cos phi0): beta = phi0 (in [0, 180)), alpha = 2.
TEST(DemAnalysis, TiltedChainGivesBetaEqualToItsAngleFromZ) {
  for (const double angle_deg : {30.0, 120.0}) {
    const double r = 0.5e-3, a = 2 * r - 1e-6, phi = angle_deg * pi / 180.0;
    Particles p;
    for (int k = 0; k < 5; ++k) p.add(k * a * Eigen::Vector3d(0, std::sin(phi), std::cos(phi)), r, density, Grain::coarse);
    const DemSystem system(p, {}, material(), material(), settings(1e-6));
    const Fabric fabric = contact_fabric(system.contact_list().spheres);
    EXPECT_NEAR(fabric.plane.alpha, 2.0, 1e-12) << angle_deg;
    EXPECT_NEAR(fabric.plane.beta_deg, angle_deg, 1e-9) << angle_deg;
  }
}

// A 5 x 5 grid in the y-z plane, overlaps delta_y along y and delta_z = 2 delta_y along z: 20
// contacts each way, so alpha_c = 0; the forces F_z = 2^1.5 F_y (Hertz, checked to 1e-12) give
// alpha_n = 2 (F_z - F_y) / (F_z + F_y), beta_n = 0; the strong chains (F_n > 1.2 <F_n> =
// 0.6 (F_y + F_z) = 2.3 F_y) are the 20 z contacts.
TEST(DemAnalysis, StifferZContactsGiveForceAnisotropyAndTheStrongChains) {
  const double r = 0.5e-3, dy = 2e-6, dz = 4e-6;
  Particles p;
  for (int k = 0; k < 25; ++k) p.add({0.0, (k % 5) * (2 * r - dy), (k / 5) * (2 * r - dz)}, r, density, Grain::coarse);
  const DemSystem system(p, {}, material(), material(), settings(1e-6));
  const ContactList contacts = system.contact_list();
  ASSERT_EQ(contacts.spheres.size(), 40u);
  const double fy = hertz_force_N(0.5 * r, dy), fz = hertz_force_N(0.5 * r, dz);
  for (const SphereContact& c : contacts.spheres) {
    const double expected = std::fabs(c.normal.z()) > 0.5 ? fz : fy;
    EXPECT_NEAR(c.normal_force_N / expected, 1.0, 1e-12);
    EXPECT_LT(c.tangential_force_N.norm(), 1e-12 * expected);  // at rest, no history
    EXPECT_NEAR(c.overlap_m / (std::fabs(c.normal.z()) > 0.5 ? dz : dy), 1.0, 1e-6);
  }
  EXPECT_LT(contact_fabric(contacts.spheres).plane.alpha, 1e-12);
  const Fabric forces = normal_force_fabric(contacts.spheres);
  EXPECT_NEAR(forces.plane.alpha, 2.0 * (fz - fy) / (fz + fy), 1e-12);
  EXPECT_NEAR(forces.plane.beta_deg, 0.0, 1e-9);
  const StrongChains strong = strong_force_chains(system.particles(), contacts.spheres);
  EXPECT_NEAR(strong.mean_normal_force_N / (0.5 * (fy + fz)), 1.0, 1e-12);
  EXPECT_EQ(strong.strong, 20u);
  EXPECT_EQ(strong.coarse_coarse, 20u);
}

// A coarse/fine cluster with its contacts counted by hand: coarse A touches coarse B (c-c) and
// 5 fines at -x, +-y, +-z (c-f); a sixth fine touches the -x fine (f-f); a seventh is free.
// N = 9, C = 7: Z = 14/9, Z_cc = 2/9, Z_cf = 10/9, Z_ff = 2/9 (sum = Z); fines with 0, 1, 2
// contacts: 1, 5, 1. Rattlers (< 2 contacts): all but A and the -x fine, which share one c-f
// contact: Z = 2 * 1 / 2 = 1. The c-c contact, 20 um deep, carries the only strong force.
TEST(DemAnalysis, CoarseFineClusterCountsZByTypeConnectivityAndRattlers) {
  const double big = 1e-3, small = 0.2e-3, d = 5e-6;
  Particles p;
  p.add({0, 0, 0}, big, density, Grain::coarse);
  p.add({2 * big - 20e-6, 0, 0}, big, density, Grain::coarse);
  const double reach = big + small - d;
  for (const Eigen::Vector3d& u : {Eigen::Vector3d(-1, 0, 0), Eigen::Vector3d(0, 1, 0), Eigen::Vector3d(0, -1, 0),
                                   Eigen::Vector3d(0, 0, 1), Eigen::Vector3d(0, 0, -1)}) {
    p.add(reach * u, small, density, Grain::fine);
  }
  p.add({-reach - (2 * small - d), 0, 0}, small, density, Grain::fine);
  p.add({0, 5e-3, 5e-3}, small, density, Grain::fine);
  const DemSystem system(p, {}, material(), material(), settings(5e-7));
  const std::vector<SphereContact> contacts = system.contact_list().spheres;
  ASSERT_EQ(contacts.size(), 7u);
  const CoordinationNumber z = coordination_number(system.particles(), contacts);
  EXPECT_EQ(z.spheres, 9u);
  EXPECT_DOUBLE_EQ(z.total, 14.0 / 9.0);
  EXPECT_DOUBLE_EQ(z.coarse_coarse, 2.0 / 9.0);
  EXPECT_DOUBLE_EQ(z.coarse_fine, 10.0 / 9.0);
  EXPECT_DOUBLE_EQ(z.fine_fine, 2.0 / 9.0);
  EXPECT_NEAR(z.coarse_coarse + z.coarse_fine + z.fine_fine, z.total, 1e-15);
  EXPECT_EQ(fines_connectivity(system.particles(), contacts), (std::vector<std::size_t>{1, 5, 1}));
  const CoordinationNumber backbone = coordination_number(system.particles(), contacts, true);
  EXPECT_EQ(backbone.spheres, 2u);
  EXPECT_EQ(backbone.contacts, 1u);
  EXPECT_DOUBLE_EQ(backbone.total, 1.0);
  EXPECT_DOUBLE_EQ(backbone.coarse_fine, 1.0);
  const StrongChains strong = strong_force_chains(system.particles(), contacts);
  EXPECT_EQ(strong.strong, 1u);
  EXPECT_EQ(strong.coarse_coarse, 1u);
}

// Cap volume of height h of a sphere of radius R: pi h^2 (3 R - h) / 3.
double cap_m3(double radius, double height) { return pi * height * height * (3 * radius - height) / 3; }

// Four layers 1 mm thick along z in a 4 mm cube: a coarse sphere centred on the plane z = 1 mm
// (half in layers 0 and 1), a coarse one 0.2 mm above z = 2 mm (a 0.2 mm cap in layer 1), a
// fine one of radius 1.5 mm centred at z = 1.5 mm (1 mm caps in layers 0 and 2, the rest in
// layer 1). Each layer's solid against the caps, and the sum against the spheres' volume:
// 1e-12. With the box periodic along z, a sphere 0.2 mm below the top has its 0.2 mm cap
// outside counted in layer 0.
TEST(DemAnalysis, LayerVoidRatiosCountSpheresCutByThePlanesByCaps) {
  const double h = 1e-3, r = 0.4e-3, big = 1.5e-3;
  Particles p;
  p.add({2e-3, 2e-3, h}, r, density, Grain::coarse);
  p.add({1e-3, 1e-3, 2 * h + r / 2}, r, density, Grain::coarse);
  p.add({2e-3, 2e-3, 1.5 * h}, big, density, Grain::fine);
  LayerBox box;
  box.upper_m = Eigen::Vector3d::Constant(4 * h);
  const std::vector<Layer> layers = layer_void_ratios(p, box);
  ASSERT_EQ(layers.size(), 4u);
  const double sphere = 4.0 / 3.0 * pi * r * r * r, fine = 4.0 / 3.0 * pi * big * big * big;
  const double cap_small = cap_m3(r, r / 2), cap_big = cap_m3(big, h);
  const double coarse[4] = {sphere / 2, sphere / 2 + cap_small, sphere - cap_small, 0.0};
  const double fines[4] = {cap_big, fine - 2 * cap_big, cap_big, 0.0};
  double total = 0.0;
  for (std::size_t k = 0; k < 4; ++k) {
    EXPECT_NEAR(layers[k].lower_m, static_cast<double>(k) * h, 1e-15);
    EXPECT_NEAR(layers[k].volume_m3, 16 * h * h * h, 1e-20);
    EXPECT_NEAR(layers[k].solid_coarse_m3, coarse[k], 1e-12 * sphere) << "layer " << k;
    EXPECT_NEAR(layers[k].solid_fine_m3, fines[k], 1e-12 * fine) << "layer " << k;
    total += layers[k].solid_coarse_m3 + layers[k].solid_fine_m3;
    const double solid = coarse[k] + fines[k];
    if (solid > 0.0) {
      EXPECT_NEAR(layers[k].ratios.e, (16 * h * h * h - solid) / solid, 1e-10);
    }
  }
  EXPECT_NEAR(total / (2 * sphere + fine), 1.0, 1e-12);

  Particles top;
  top.add({2e-3, 2e-3, 4 * h - r / 2}, r, density, Grain::coarse);
  box.periodic_along_axis = true;
  const std::vector<Layer> wrapped = layer_void_ratios(top, box);
  EXPECT_NEAR(wrapped[0].solid_coarse_m3, cap_m3(r, r / 2), 1e-12 * sphere);
  EXPECT_NEAR(wrapped[3].solid_coarse_m3, sphere - cap_m3(r, r / 2), 1e-12 * sphere);
}

// Eqs 4.1-4.3: e, e_c, e_f from their forms in f_c against the definitions by volumes (1e-14).
TEST(DemAnalysis, VoidRatiosFollowTheirDefinitions) {
  const double volume = 1e-6, coarse = 4e-7, fine = 1.5e-7, voids = volume - coarse - fine;
  const VoidRatios v = void_ratios(volume, coarse, fine);
  EXPECT_NEAR(v.e / (voids / (coarse + fine)), 1.0, 1e-14);
  EXPECT_NEAR(v.e_c / ((voids + fine) / coarse), 1.0, 1e-14);
  EXPECT_NEAR(v.e_f / (voids / fine), 1.0, 1e-14);
  EXPECT_NEAR(v.fines_content, fine / (coarse + fine), 1e-15);
  EXPECT_TRUE(std::isinf(void_ratios(volume, coarse, 0.0).e_f));
  EXPECT_NEAR(void_ratios(volume, coarse, 0.0).e_c, void_ratios(volume, coarse, 0.0).e, 1e-15);
}

// 27 touching spheres (coarse and fine) with random velocities and spins against a floor: at
// the setup evaluation (same velocities, empty histories) the contact list's forces on each
// sphere sum to the force loop's (1e-12 of the largest force), and it counts the loop's
// contacts. Asking for the list each step changes nothing: positions after 200 steps are
// bit-identical to a run that never asked.
TEST(DemAnalysis, ContactListReproducesTheForceLoopAndChangesNothing) {
  std::mt19937_64 random(11);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  Particles p;
  for (int k = 0; k < 27; ++k) {
    const double r = k % 3 == 0 ? 0.25e-3 : 0.5e-3;
    p.add({(k % 3) * 0.9e-3, (k / 3 % 3) * 0.9e-3, r - 5e-6 + (k / 9) * 0.9e-3}, r, density,
          k % 3 == 0 ? Grain::fine : Grain::coarse, 0.05 * Eigen::Vector3d(unit(random), unit(random), unit(random)));
    p.angular_velocity_rad_s.back() = 50.0 * Eigen::Vector3d(unit(random), unit(random), unit(random));
  }
  const std::vector<PlaneWall> floor(1);
  DemSystem asked(p, floor, material(), material(), settings(2e-7));
  DemSystem quiet(p, floor, material(), material(), settings(2e-7));
  const ContactList contacts = asked.contact_list();
  EXPECT_EQ(contacts.spheres.size(), asked.contacts());
  EXPECT_GT(contacts.walls.size(), 0u);
  std::vector<Eigen::Vector3d> sum(p.size(), Eigen::Vector3d::Zero());
  for (const SphereContact& c : contacts.spheres) {
    sum[c.i] += c.force_N();
    sum[c.j] -= c.force_N();
  }
  for (const WallContact& c : contacts.walls) sum[c.sphere] += c.force_N;
  double largest = 0.0;
  for (const Eigen::Vector3d& f : asked.particles().force_N) largest = std::max(largest, f.norm());
  for (std::size_t i = 0; i < p.size(); ++i) {
    EXPECT_LT((sum[i] - asked.particles().force_N[i]).norm(), 1e-12 * largest) << "sphere " << i;
  }
  for (int s = 0; s < 200; ++s) {
    asked.step();
    quiet.step();
    (void)asked.contact_list();
  }
  for (std::size_t i = 0; i < p.size(); ++i) EXPECT_EQ(asked.particles().position_m[i], quiet.particles().position_m[i]);
}

// 64 spheres (r 0.45-0.5 mm, jittered grid) in a 4 mm box of six walls, no gravity, the
// default material between the spheres (friction, rolling resistance, e = 0.3) and smooth
// walls: the walls close in to 3.75 mm at 5 cm/s, stop, and the packing settles (30,000
// steps). The Love-Weber stress with the wall contacts then equals the wall stresses on the
// diagonal and the two walls of an axis agree (1e-3; reached: 2e-7). Smooth walls, because
// the wall friction's tractions also enter the stress: with mu = 0.5 on the walls the wall
// normal stresses of a packing closed to 3.55 mm exceed the contact stress by 60 % (and it is the contact
// stress that equals the sum over the wall tractions, x (x) t, to 1e-4).
TEST(DemAnalysis, CompressedPackingContactStressEqualsTheWallStress) {
  std::mt19937_64 random(7);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  const double box = 4e-3, closed = 3.75e-3, speed = 0.05;
  Particles p;
  for (int k = 0; k < 64; ++k) {
    const Eigen::Vector3d jitter = 0.02e-3 * Eigen::Vector3d(unit(random), unit(random), unit(random));
    p.add(Eigen::Vector3d((k % 4 + 0.5) * 1e-3, (k / 4 % 4 + 0.5) * 1e-3, (k / 16 + 0.5) * 1e-3) + jitter,
          0.45e-3 + 0.05e-3 * unit(random), density, Grain::coarse);
  }
  std::vector<PlaneWall> walls;
  for (int d = 0; d < 3; ++d) {
    PlaneWall low, high;
    low.normal = Eigen::Vector3d::Unit(d);
    low.velocity_m_s = speed * low.normal;
    high.normal = -Eigen::Vector3d::Unit(d);
    high.point_m = box * Eigen::Vector3d::Unit(d);
    high.velocity_m_s = speed * high.normal;
    walls.push_back(low);
    walls.push_back(high);
  }
  Material smooth = material();  // frictionless walls: their tractions are normal only
  smooth.friction = 0.0;
  smooth.rolling_friction = 0.0;
  DemSystem system(p, walls, material(), smooth, settings(1e-6));
  system.run(std::lround(0.5 * (box - closed) / speed / 1e-6));
  for (PlaneWall& w : system.walls()) w.velocity_m_s.setZero();
  system.run(30000);
  const std::vector<PlaneWall>& sides = system.walls();
  EXPECT_NEAR(cuboid_size_m(sides).x(), closed, 1e-9);
  const Eigen::Matrix3d sigma = contact_stress_Pa(system.contact_list(), cuboid_size_m(sides).prod());
  const Eigen::Vector3d walls_Pa = cuboid_stress_Pa(sides);
  EXPECT_GT(walls_Pa.minCoeff(), 1e3) << "the packing should be jammed";
  for (int d = 0; d < 3; ++d) {
    const double low = cuboid_face_stress_Pa(sides, static_cast<Face>(2 * d));
    const double high = cuboid_face_stress_Pa(sides, static_cast<Face>(2 * d + 1));
    EXPECT_NEAR(low / high, 1.0, 1e-3) << "axis " << d;
    EXPECT_NEAR(sigma(d, d) / walls_Pa[d], 1.0, 1e-3) << "axis " << d << ": " << sigma(d, d) << " vs " << walls_Pa[d];
  }
  std::printf("wall stresses %.6g %.6g %.6g Pa, contact stress / wall stress - 1: %.2g %.2g %.2g, Z %.3f\n",
              walls_Pa[0], walls_Pa[1], walls_Pa[2], sigma(0, 0) / walls_Pa[0] - 1, sigma(1, 1) / walls_Pa[1] - 1,
              sigma(2, 2) / walls_Pa[2] - 1, coordination_number(system.particles(), system.contact_list().spheres).total);
}

TEST(DemAnalysis, CuboidMeasuresRefuseWallsThatAreNotACuboid) {
  std::vector<PlaneWall> walls(6);  // all facing +z
  EXPECT_THROW(cuboid_size_m(walls), std::invalid_argument);
  walls.resize(5);
  EXPECT_THROW(cuboid_stress_Pa(walls), std::invalid_argument);
}

}  // namespace
}  // namespace suffusion::dem
