// Biot consolidation with the mixed Q8/Q4 element against the classical solutions:
// - Terzaghi 1-D consolidation (a column under a sudden load, drained at the top): pore
//   pressure within 1 % of the load and settlement within 1 % of its final value at
//   T_v = 0.05 ... 1 (Terzaghi 1943; the series of Verruijt, Theory and Problems of Poroelasticity
//   2016, §2.3);
// - Mandel's problem (a strip squeezed between smooth rigid plates, drained at its sides):
//   the centre pressure, with its Mandel-Cryer rise above the undrained value, and the pressure
//   across the strip within 2 % of the initial pressure (Mandel 1953; Cheng & Detournay 1988,
//   Abousleiman et al. 1996 for the series);
// - manufactured solutions of one backward-Euler step on the unit square (body force and
//   fluid source from the chosen fields): errors fall at the orders the shape functions allow,
//   measured between 8 x 8 and 16 x 16 elements and accepted within 0.2 (0.1 for order 1) of them.
// - a geostatic initial stress in equilibrium with gravity, and the oedometric settlement of a
//   column under its weight without it (exact).
// Incompressible constituents (alpha = 1, S = 0), so nu_u = 1/2 and B = 1.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <numbers>
#include <Eigen/LU>
#include <vector>

#include "suffusion/fem/poroelastic_model.hpp"
#include "suffusion/fem/shape_functions.hpp"

namespace suffusion::fem {
namespace {

using std::numbers::pi;

// Terzaghi: excess pore pressure over the load at depth z below the drained top of a layer of
// height H, and the degree of consolidation, at the time factor T = c_v t / H^2.
double terzaghi_pressure_ratio(double z_over_H, double T) {
  double sum = 0.0;
  for (int m = 0; m < 200; ++m) {
    const double M = pi * (2 * m + 1) / 2.0;
    sum += 2.0 / M * std::sin(M * z_over_H) * std::exp(-M * M * T);
  }
  return sum;
}

double terzaghi_consolidation_degree(double T) {
  double sum = 0.0;
  for (int m = 0; m < 200; ++m) {
    const double M = pi * (2 * m + 1) / 2.0;
    sum += 2.0 / (M * M) * std::exp(-M * M * T);
  }
  return 1.0 - sum;
}

// Backward-Euler steps growing geometrically from dt_first, each check time reached exactly;
// `check` runs at each of them with its index.
template <class Step, class Check>
void march(double dt_first, double growth, const std::vector<double>& check_times, Step step, Check check) {
  double t = 0.0, dt = dt_first;
  for (std::size_t next = 0; next < check_times.size(); dt *= growth) {
    const double remaining = check_times[next] - t;
    const bool lands = dt >= remaining * (1 - 1e-12);
    step(lands ? remaining : dt);
    t = lands ? check_times[next] : t + dt;
    if (lands) check(next++);
  }
}

TEST(FemConsolidation, TerzaghiPorePressureAndSettlementWithinOnePercent) {
  const double H = 10.0, load = 100e3;
  PoroelasticMaterial material;
  material.young_modulus_Pa = 20e6;
  material.poisson_ratio = 0.25;
  material.hydraulic_conductivity_m_s = 1e-7;
  const double cv = material.mobility_m2_Pa_s() * material.constrained_modulus_Pa();
  RectangleMeshSpec spec;
  spec.width_m = 1.0;
  spec.height_m = H;
  spec.nx = 1;
  spec.ny = 40;
  spec.y_ratio = 0.95;  // finer toward the drained top, where the early gradients are
  PoroelasticModel model(rectangle_mesh(spec), material);
  model.fix_displacement("left", 0);
  model.fix_displacement("right", 0);
  model.fix_displacement("bottom", 0);
  model.fix_displacement("bottom", 1);
  model.add_traction("top", {0.0, -load});
  model.step(0.0);  // undrained: the load goes to the water
  model.fix_pressure("top");
  const int top = model.mesh().node_group("top").front();
  const std::vector<int>& axis = model.mesh().node_group("left");
  for (const int n : axis) {
    if (n == top) continue;
    if (model.mesh().corner_nodes()[static_cast<std::size_t>(n)]) {
      EXPECT_NEAR(model.pressure_Pa(n), load, 1e-6 * load);
    }
  }
  const double final_settlement = load * H / material.constrained_modulus_Pa();
  const std::vector<double> T_checks{0.05, 0.1, 0.2, 0.5, 1.0};
  std::vector<double> times;
  for (const double T : T_checks) times.push_back(T * H * H / cv);
  int checked = 0;
  march(1e-4 * H * H / cv, 1.05, times, [&](double dt) { model.step(dt); }, [&](std::size_t k) {
    const double T = T_checks[k];
    double worst = 0.0;
    for (const int n : axis) {
      if (!model.mesh().corner_nodes()[static_cast<std::size_t>(n)]) continue;
      const double z = H - model.mesh().nodes_m[static_cast<std::size_t>(n)].y();
      worst = std::max(worst, std::abs(model.pressure_Pa(n) / load - terzaghi_pressure_ratio(z / H, T)));
    }
    EXPECT_LE(worst, 0.01) << "T_v = " << T;
    const double settlement = -model.displacement_m(top, 1);
    const double degree_error = settlement / final_settlement - terzaghi_consolidation_degree(T);
    EXPECT_LE(std::abs(degree_error), 0.01) << "T_v = " << T;
    std::printf("Terzaghi T_v = %.2f: pressure error <= %.4f of the load, settlement %+.4f of the final\n", T, worst,
                degree_error);
    ++checked;
  });
  EXPECT_EQ(checked, 5);
}

// Mandel: the roots of tan(a) = C a, C = (1 - nu) / (nu_u - nu), one in each
// (n pi, n pi + pi/2), by bisection.
std::vector<double> mandel_roots(double C, int count) {
  std::vector<double> roots;
  for (int n = 0; n < count; ++n) {
    double lo = n * pi + 1e-12, hi = n * pi + pi / 2 - 1e-12;
    const auto f = [C](double a) { return std::sin(a) - C * a * std::cos(a); };
    const double f_lo = f(lo);
    for (int k = 0; k < 200; ++k) {
      const double mid = 0.5 * (lo + hi);
      if ((f(mid) < 0) == (f_lo < 0)) lo = mid; else hi = mid;
    }
    roots.push_back(0.5 * (lo + hi));
  }
  return roots;
}

// Pore pressure over p_0 at x / a across the strip at the time factor T = c t / a^2.
double mandel_pressure_ratio(const std::vector<double>& roots, double x_over_a, double T) {
  double sum = 0.0;
  for (const double a : roots) {
    sum += std::sin(a) / (a - std::sin(a) * std::cos(a)) * (std::cos(a * x_over_a) - std::cos(a)) * std::exp(-a * a * T);
  }
  return 2.0 * sum;
}

TEST(FemConsolidation, MandelCryerRiseAndPressureWithinTwoPercent) {
  const double a = 1.0, b = 1.0, force = 1e4;  // half-width, half-height [m]; force on the half plate [N/m]
  PoroelasticMaterial material;
  material.young_modulus_Pa = 1e7;
  material.poisson_ratio = 0.2;
  material.hydraulic_conductivity_m_s = 1e-6;
  const double c = material.mobility_m2_Pa_s() * material.constrained_modulus_Pa();
  const double nu = material.poisson_ratio, nu_u = 0.5;
  const double p0 = force / (2.0 * a);  // B (1 + nu_u) F / (3 a) with B = 1
  const std::vector<double> roots = mandel_roots((1 - nu) / (nu_u - nu), 400);
  ASSERT_NEAR(mandel_pressure_ratio(roots, 0.0, 1e-7), 1.0, 1e-3);  // the series starts at p_0

  RectangleMeshSpec spec;
  spec.width_m = a;
  spec.height_m = b;
  spec.nx = 24;
  spec.ny = 4;
  spec.x_ratio = 0.93;  // finer toward the drained side x = a
  PoroelasticModel model(rectangle_mesh(spec), material);
  model.fix_displacement("left", 0);    // symmetry x = 0
  model.fix_displacement("bottom", 1);  // symmetry y = 0
  model.tie_displacement("top", 1);     // the smooth rigid plate
  const std::vector<int>& top = model.mesh().node_group("top");
  model.add_nodal_force(model.dofs().displacement(top.front(), 1), -force);
  model.step(0.0);
  model.fix_pressure("right");          // drained side, from t = 0+
  const std::vector<int>& bottom = model.mesh().node_group("bottom");
  const auto centre = bottom.front();
  EXPECT_NEAR(model.pressure_Pa(centre), p0, 0.01 * p0);

  const std::vector<double> T_checks{0.01, 0.02, 0.05, 0.1, 0.2, 0.5, 1.0};
  std::vector<double> times;
  for (const double T : T_checks) times.push_back(T * a * a / c);
  double highest = 0.0;
  int checked = 0;
  const auto step = [&](double dt) {
    model.step(dt);
    highest = std::max(highest, model.pressure_Pa(centre));
  };
  march(1e-5 * a * a / c, 1.04, times, step, [&](std::size_t k) {
    double worst = 0.0;
    for (const int n : bottom) {
      if (!model.mesh().corner_nodes()[static_cast<std::size_t>(n)]) continue;
      const double x = model.mesh().nodes_m[static_cast<std::size_t>(n)].x();
      worst = std::max(worst, std::abs(model.pressure_Pa(n) / p0 - mandel_pressure_ratio(roots, x / a, T_checks[k])));
    }
    EXPECT_LE(worst, 0.02) << "T = " << T_checks[k];
    std::printf("Mandel T = %.2f: pressure error <= %.4f of p_0\n", T_checks[k], worst);
    ++checked;
  });
  EXPECT_EQ(checked, 7);
  // Mandel-Cryer: the centre pressure rises above p_0 before it falls (analytically to about
  // 1.1 p_0 for nu = 0.2), because the drained sides soften and the load moves to the core.
  double analytic_highest = 0.0;
  for (double T = 1e-4; T < 0.5; T *= 1.02) analytic_highest = std::max(analytic_highest, mandel_pressure_ratio(roots, 0.0, T));
  EXPECT_GT(analytic_highest, 1.05);
  EXPECT_NEAR(highest / p0, analytic_highest, 0.02);
  std::printf("Mandel-Cryer: highest centre pressure %.4f p_0 (series %.4f)\n", highest / p0, analytic_highest);
}

// The manufactured fields (U in m, P in Pa) and their gradients.
struct Manufactured {
  double U = 1e-3, P = 1e4;
  Eigen::Vector2d u(const Eigen::Vector2d& x) const {
    return U * Eigen::Vector2d(std::sin(pi * x.x()) * std::sin(pi * x.y()), std::cos(pi * x.x()) * std::sin(pi * x.y()));
  }
  Eigen::Matrix2d grad_u(const Eigen::Vector2d& x) const {  // (i, j) = d u_i / d x_j
    const double sx = std::sin(pi * x.x()), cx = std::cos(pi * x.x()), sy = std::sin(pi * x.y()), cy = std::cos(pi * x.y());
    Eigen::Matrix2d g;
    g << pi * cx * sy, pi * sx * cy, -pi * sx * sy, pi * cx * cy;
    return U * g;
  }
  double p(const Eigen::Vector2d& x) const { return P * std::cos(pi * x.x()) * std::cos(pi * x.y()); }
  Eigen::Vector2d grad_p(const Eigen::Vector2d& x) const {
    return -P * pi * Eigen::Vector2d(std::sin(pi * x.x()) * std::cos(pi * x.y()), std::cos(pi * x.x()) * std::sin(pi * x.y()));
  }
};

struct FieldErrors {
  double u_L2, u_H1, p_L2, p_H1;  // norms of the error over U, or over P
};

// One backward-Euler step from rest on an n x n mesh of the unit square, the body force and
// fluid source computed from the manufactured fields, their boundary values prescribed.
FieldErrors manufactured_errors(const Manufactured& exact, int n) {
  PoroelasticMaterial material;
  material.storage_1_Pa = 1e-9;
  const double dt = 100.0;
  const Eigen::Matrix3d D = material.plane_strain_stiffness_Pa();
  const auto total_stress = [&](const Eigen::Vector2d& x) {
    const Eigen::Matrix2d g = exact.grad_u(x);
    const Eigen::Vector3d s = D * Eigen::Vector3d(g(0, 0), g(1, 1), g(0, 1) + g(1, 0));
    return Eigen::Vector3d(s[0] - exact.p(x), s[1] - exact.p(x), s[2]);
  };
  // b = -div sigma by central differences of the exact stress (error ~1e-8 of b, far below
  // the discretisation errors measured).
  const auto body_force = [&](const Eigen::Vector2d& x) -> Eigen::Vector2d {
    const double h = 1e-4;
    const Eigen::Vector2d dx(h, 0.0), dy(0.0, h);
    const Eigen::Vector3d ds_dx = (total_stress(x + dx) - total_stress(x - dx)) / (2 * h);
    const Eigen::Vector3d ds_dy = (total_stress(x + dy) - total_stress(x - dy)) / (2 * h);
    return -Eigen::Vector2d(ds_dx[0] + ds_dy[2], ds_dx[2] + ds_dy[1]);
  };
  // (alpha div u + S p) / dt - k/gamma_w laplacian p, from u = p = 0 at the step's start.
  const auto source = [&](const Eigen::Vector2d& x) {
    return (exact.grad_u(x).trace() + material.storage_1_Pa * exact.p(x)) / dt +
           material.mobility_m2_Pa_s() * 2.0 * pi * pi * exact.p(x);
  };
  RectangleMeshSpec spec;
  spec.nx = spec.ny = n;
  PoroelasticModel model(rectangle_mesh(spec), material);
  const Mesh& mesh = model.mesh();
  const std::vector<bool> corner = mesh.corner_nodes();
  for (const std::string side : {"left", "right", "bottom", "top"}) {
    for (const int node : mesh.node_group(side)) {
      const Eigen::Vector2d x = mesh.nodes_m[static_cast<std::size_t>(node)];
      for (int c = 0; c < 2; ++c) {
        const int dof = model.dofs().displacement(node, c);
        if (!model.dofs().fixed(dof)) model.prescribe(dof, exact.u(x)[c]);
      }
      if (corner[static_cast<std::size_t>(node)] && !model.dofs().fixed(model.dofs().pressure(node))) {
        model.prescribe(model.dofs().pressure(node), exact.p(x));
      }
    }
  }
  model.add_body_force(body_force);
  model.add_fluid_source(source);
  model.step(dt);
  FieldErrors sq{0.0, 0.0, 0.0, 0.0};
  for (std::size_t e = 0; e < mesh.element_count(); ++e) {
    const auto& element = mesh.elements[e];
    ElementCoordinates x;
    Eigen::Matrix<double, 2, 8> u;
    Vector4 p;
    for (std::size_t a = 0; a < 8; ++a) {
      x.col(static_cast<Eigen::Index>(a)) = mesh.nodes_m[static_cast<std::size_t>(element[a])];
      u.col(static_cast<Eigen::Index>(a)) << model.displacement_m(element[a], 0), model.displacement_m(element[a], 1);
      if (a < 4) p[static_cast<Eigen::Index>(a)] = model.pressure_Pa(element[a]);
    }
    for (const QuadraturePoint& q : gauss_square(3)) {
      const Eigen::Vector2d at = x * serendipity8(q.xi);
      const Eigen::Matrix2d J = serendipity8_gradients(q.xi) * x.transpose();
      const double w = q.weight * J.determinant();
      const Eigen::Matrix2d J_inv = J.inverse();
      const Eigen::Matrix2d grad_u = u * (J_inv * serendipity8_gradients(q.xi)).transpose();
      const Eigen::Vector2d grad_p = (J_inv * bilinear4_gradients(q.xi)) * p;
      sq.u_L2 += w * (u * serendipity8(q.xi) - exact.u(at)).squaredNorm();
      sq.u_H1 += w * (grad_u - exact.grad_u(at)).squaredNorm();
      sq.p_L2 += w * std::pow(bilinear4(q.xi).dot(p) - exact.p(at), 2);
      sq.p_H1 += w * (grad_p - exact.grad_p(at)).squaredNorm();
    }
  }
  const double P = exact.P > 0.0 ? exact.P : 1.0;
  return {std::sqrt(sq.u_L2) / exact.U, std::sqrt(sq.u_H1) / exact.U, std::sqrt(sq.p_L2) / P, std::sqrt(sq.p_H1) / P};
}

// Observed orders between the two finest of the 4, 8, 16 meshes.
FieldErrors observed_rates(const Manufactured& exact, const char* label) {
  std::vector<FieldErrors> e;
  for (const int n : {4, 8, 16}) {
    e.push_back(manufactured_errors(exact, n));
    std::printf("%s, %2d x %2d: errors u L2 %.3e, H1 %.3e (of U); p L2 %.3e, H1 %.3e (of P)\n", label, n, n,
                e.back().u_L2, e.back().u_H1, e.back().p_L2, e.back().p_H1);
  }
  const auto rate = [&](double FieldErrors::*f) { return std::log2(e[1].*f / e[2].*f); };
  const FieldErrors r{rate(&FieldErrors::u_L2), rate(&FieldErrors::u_H1), rate(&FieldErrors::p_L2), rate(&FieldErrors::p_H1)};
  std::printf("%s rates: u L2 %.2f, H1 %.2f; p L2 %.2f, H1 %.2f\n", label, r.u_L2, r.u_H1, r.p_L2, r.p_H1);
  return r;
}

// Without pressure the displacement reaches the serendipity element's own orders: 3 in L2,
// 2 in H1 (measured 3.02 and 2.01).
TEST(FemConsolidation, ManufacturedElasticFieldConvergesAtOrdersThreeAndTwo) {
  Manufactured exact;
  exact.P = 0.0;
  const FieldErrors r = observed_rates(exact, "elastic");
  EXPECT_NEAR(r.u_L2, 3.0, 0.2);
  EXPECT_NEAR(r.u_H1, 2.0, 0.2);
}

// Coupled, the Darcy term weighs the pressure in H1, where bilinear functions converge at
// order 1; that caps the displacement's L2 order at 2 (the duality argument gives h times the
// H1 errors of both fields). Expected: u 2 (L2) and 2 (H1), p 2 (L2) and 1 (H1) (measured 2.03,
// 2.01, 1.99, 1.00).
TEST(FemConsolidation, ManufacturedCoupledFieldsConvergeAtTheMixedOrders) {
  const FieldErrors r = observed_rates(Manufactured{}, "coupled");
  EXPECT_NEAR(r.u_L2, 2.0, 0.2);
  EXPECT_NEAR(r.u_H1, 2.0, 0.2);
  EXPECT_NEAR(r.p_L2, 2.0, 0.2);
  EXPECT_NEAR(r.p_H1, 1.0, 0.1);
}

// A drained column under its buoyant weight gamma' (water hydrostatic, p_w the excess):
// started from the geostatic state sigma'_yy = -gamma' depth, sigma'_xx = K_0 sigma'_yy with
// K_0 = nu / (1 - nu), it stays put; started stress-free, its top settles by the oedometric
// gamma' H^2 / (2 M) (exact for the quadratic displacement the Q8 element holds).
TEST(FemConsolidation, AGeostaticInitialStressIsInEquilibriumWithGravity) {
  const double H = 10.0, gamma = 10e3;  // buoyant unit weight [N/m^3]
  PoroelasticMaterial material;
  material.poisson_ratio = 0.25;
  const double K0 = material.poisson_ratio / (1.0 - material.poisson_ratio);
  const auto settle = [&](bool geostatic) {
    RectangleMeshSpec spec;
    spec.height_m = H;
    spec.ny = 8;
    PoroelasticModel model(rectangle_mesh(spec), material);
    model.fix_displacement("left", 0);
    model.fix_displacement("right", 0);
    model.fix_displacement("bottom", 1);
    model.fix_pressure("all");
    model.add_body_force([&](const Eigen::Vector2d&) { return Eigen::Vector2d(0.0, -gamma); });
    if (geostatic) {
      model.set_initial_effective_stress([&](const Eigen::Vector2d& x) {
        const double vertical = -gamma * (H - x.y());
        return Eigen::Vector3d(K0 * vertical, vertical, 0.0);
      });
    }
    model.step(1.0);
    const int top = model.mesh().node_group("top").front();
    if (geostatic) {
      const PointStress s = model.centre_stress(0);  // the bottom element, centre at y = H/16
      EXPECT_NEAR(s.effective_Pa.y(), -gamma * (H - H / 16), 1e-9 * gamma * H);
      EXPECT_NEAR(s.effective_Pa.x(), K0 * s.effective_Pa.y(), 1e-9 * gamma * H);
    }
    return -model.displacement_m(top, 1);
  };
  EXPECT_LE(std::abs(settle(true)), 1e-15);
  const double expected = gamma * H * H / (2.0 * material.constrained_modulus_Pa());
  EXPECT_NEAR(settle(false), expected, 1e-9 * expected);
}

}  // namespace
}  // namespace suffusion::fem
