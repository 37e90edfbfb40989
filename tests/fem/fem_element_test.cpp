// The mixed element's parts: shape functions (partition of unity, nodal interpolation,
// gradients against central differences), the element Jacobian against finite differences
// of its residual on random states (relative error <= 1e-6 per block), the patch test
// (distorted elements reproduce a linear displacement field and its constant stress to 1e-9)
// the mesh checks (each fault named), the inverted element's values, and the mixed-system solver's choice between LDL^T and LU.
#include <gtest/gtest.h>

#include <random>
#include <string>

#include <Eigen/Dense>

#include "suffusion/fem/assembly.hpp"
#include "suffusion/fem/element_geometry.hpp"
#include "suffusion/fem/inverted_element.hpp"
#include "suffusion/fem/mesh.hpp"
#include "suffusion/fem/mixed_system_solver.hpp"
#include "suffusion/fem/poroelastic_model.hpp"
#include "suffusion/fem/shape_functions.hpp"

namespace suffusion::fem {
namespace {

TEST(FemShapeFunctions, PartitionOfUnityNodalValuesAndGradients) {
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (int k = 0; k < 20; ++k) {
    const Eigen::Vector2d xi(u(rng), u(rng));
    EXPECT_NEAR(serendipity8(xi).sum(), 1.0, 1e-14);
    EXPECT_NEAR(bilinear4(xi).sum(), 1.0, 1e-14);
    EXPECT_NEAR(serendipity8_gradients(xi).rowwise().sum().norm(), 0.0, 1e-13);
    const double h = 1e-6;
    for (int d = 0; d < 2; ++d) {
      Eigen::Vector2d step = Eigen::Vector2d::Zero();
      step[d] = h;
      const Vector8 fd8 = (serendipity8(xi + step) - serendipity8(xi - step)) / (2 * h);
      const Vector4 fd4 = (bilinear4(xi + step) - bilinear4(xi - step)) / (2 * h);
      EXPECT_LT((fd8 - serendipity8_gradients(xi).row(d).transpose()).norm(), 1e-8);
      EXPECT_LT((fd4 - bilinear4_gradients(xi).row(d).transpose()).norm(), 1e-8);
    }
  }
  for (int a = 0; a < 8; ++a) {
    const Vector8 n = serendipity8(reference_nodes()[static_cast<std::size_t>(a)]);
    for (int b = 0; b < 8; ++b) EXPECT_NEAR(n[b], a == b ? 1.0 : 0.0, 1e-15);
  }
}

ElementCoordinates distorted_element() {
  ElementCoordinates x;
  x.col(0) << 0.0, 0.0;
  x.col(1) << 2.1, 0.2;
  x.col(2) << 2.4, 1.9;
  x.col(3) << -0.2, 1.5;
  for (int a = 0; a < 4; ++a) x.col(4 + a) = 0.5 * (x.col(a) + x.col((a + 1) % 4));
  x.col(5) += Eigen::Vector2d(0.08, 0.03);  // a curved side
  return x;
}

// Each block of the Jacobian against central differences of the residual.
TEST(FemPoroelasticElement, JacobianMatchesFiniteDifferencesPerBlock) {
  PoroelasticMaterial material;
  material.storage_1_Pa = 1e-8;
  const ElementCoordinates x = distorted_element();
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (int trial = 0; trial < 5; ++trial) {
    ElementVector now, old;
    for (int k = 0; k < element_dofs; ++k) {
      const double scale = k < 16 ? 1e-3 : 1e4;  // m, Pa
      now[k] = scale * u(rng);
      old[k] = scale * u(rng);
    }
    const double dt = 10.0;
    const ElementMatrix J = poroelastic_element(x, material, now, old, dt).jacobian;
    ElementMatrix fd;
    for (int j = 0; j < element_dofs; ++j) {
      const double h = (j < 16 ? 1e-3 : 1e4) * 1e-6;
      ElementVector plus = now, minus = now;
      plus[j] += h;
      minus[j] -= h;
      fd.col(j) = (poroelastic_element(x, material, plus, old, dt).residual -
                   poroelastic_element(x, material, minus, old, dt).residual) / (2 * h);
    }
    const int sizes[] = {16, 4}, starts[] = {0, 16};
    for (int bi = 0; bi < 2; ++bi) {
      for (int bj = 0; bj < 2; ++bj) {
        const Eigen::MatrixXd a = J.block(starts[bi], starts[bj], sizes[bi], sizes[bj]);
        const Eigen::MatrixXd b = fd.block(starts[bi], starts[bj], sizes[bi], sizes[bj]);
        EXPECT_LE((a - b).norm(), 1e-6 * a.norm()) << "block (" << bi << ", " << bj << ")";
      }
    }
  }
}

// A linear displacement field imposed on the boundary of a mesh of distorted elements: every
// node follows it and every element's stress is the field's constant stress.
TEST(FemPoroelasticElement, PatchTestReproducesALinearField) {
  RectangleMeshSpec spec;
  spec.width_m = 2.0;
  spec.height_m = 1.0;
  spec.nx = 3;
  spec.ny = 2;
  Mesh mesh = rectangle_mesh(spec);
  // Move the interior corner nodes off the grid (mid-side nodes stay at their sides' middles).
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> shift(-0.12, 0.12);
  const std::vector<bool> corner = mesh.corner_nodes();
  for (int n : mesh.node_group("all")) {
    const Eigen::Vector2d at = mesh.nodes_m[static_cast<std::size_t>(n)];
    const bool boundary = at.x() == 0.0 || at.x() == 2.0 || at.y() == 0.0 || at.y() == 1.0;
    if (corner[static_cast<std::size_t>(n)] && !boundary) mesh.nodes_m[static_cast<std::size_t>(n)] += Eigen::Vector2d(shift(rng), shift(rng));
  }
  for (const auto& element : mesh.elements) {
    for (std::size_t a = 0; a < 4; ++a) {
      mesh.nodes_m[static_cast<std::size_t>(element[a + 4])] =
          0.5 * (mesh.nodes_m[static_cast<std::size_t>(element[a])] + mesh.nodes_m[static_cast<std::size_t>(element[(a + 1) % 4])]);
    }
  }
  const Eigen::Matrix2d grad{{1e-3, 2e-4}, {-5e-4, -2e-3}};  // du_i / dx_j
  const auto field = [&](const Eigen::Vector2d& x) -> Eigen::Vector2d { return grad * x; };
  PoroelasticMaterial material;
  PoroelasticModel model(mesh, material);
  model.fix_pressure("all");
  for (const std::string side : {"left", "right", "bottom", "top"}) {
    for (const int n : mesh.node_group(side)) {
      const Eigen::Vector2d value = field(mesh.nodes_m[static_cast<std::size_t>(n)]);
      for (int c = 0; c < 2; ++c) {
        if (!model.dofs().fixed(model.dofs().displacement(n, c))) model.prescribe(model.dofs().displacement(n, c), value[c]);
      }
    }
  }
  model.step(1.0);
  for (const int n : mesh.node_group("all")) {
    const Eigen::Vector2d expected = field(mesh.nodes_m[static_cast<std::size_t>(n)]);
    EXPECT_NEAR(model.displacement_m(n, 0), expected.x(), 1e-15) << "node " << n;
    EXPECT_NEAR(model.displacement_m(n, 1), expected.y(), 1e-15) << "node " << n;
  }
  const Eigen::Vector3d strain(grad(0, 0), grad(1, 1), grad(0, 1) + grad(1, 0));
  const Eigen::Vector3d stress = material.plane_strain_stiffness_Pa() * strain;
  for (int e = 0; e < static_cast<int>(mesh.element_count()); ++e) {
    EXPECT_LE((model.centre_stress(e).effective_Pa - stress).norm(), 1e-9 * stress.norm()) << "element " << e;
  }
}

TEST(FemMesh, EachFaultIsNamed) {
  const auto message = [](const Mesh& mesh) {
    try {
      check_mesh(mesh);
    } catch (const std::invalid_argument& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  RectangleMeshSpec spec;
  spec.nx = 2;
  spec.ny = 1;
  const Mesh good = rectangle_mesh(spec);
  EXPECT_EQ(message(good), "no error");

  Mesh inverted = good;
  std::swap(inverted.elements[1][1], inverted.elements[1][3]);
  std::swap(inverted.elements[1][4], inverted.elements[1][7]);
  std::swap(inverted.elements[1][5], inverted.elements[1][6]);
  EXPECT_NE(message(inverted).find("element 1 is inverted"), std::string::npos) << message(inverted);

  Mesh flat = good;
  for (std::size_t a : {2u, 3u, 6u}) flat.nodes_m[static_cast<std::size_t>(flat.elements[0][a])].y() = 0.0;
  EXPECT_NE(message(flat).find("element 0 is"), std::string::npos) << message(flat);

  Mesh unused = good;
  unused.nodes_m.emplace_back(5.0, 5.0);
  EXPECT_NE(message(unused).find("node " + std::to_string(good.node_count()) + " belongs to no element"),
            std::string::npos);

  Mesh repeated = good;
  repeated.elements[0][5] = repeated.elements[0][4];
  EXPECT_NE(message(repeated).find("element 0 repeats node"), std::string::npos) << message(repeated);

  Mesh out_of_range = good;
  out_of_range.elements[1][2] = 999;
  EXPECT_NE(message(out_of_range).find("element 1 names node 999"), std::string::npos) << message(out_of_range);

  EXPECT_THROW(good.node_group("crest"), std::invalid_argument);
}

// An element folded over by a deformation: point_geometry throws InvertedElement with its
// determinant, and the located fault names the element and the step's start.
TEST(FemElementGeometry, AnInvertedElementCarriesItsValues) {
  RectangleMeshSpec spec;
  spec.nx = 1;
  spec.ny = 1;
  const Mesh mesh = rectangle_mesh(spec);
  NodeCoordinates x = element_coordinates(mesh, 0);
  x.row(0) *= -1.0;  // mirrored: the same area, clockwise
  try {
    point_geometry(x, Eigen::Vector2d::Zero());
    FAIL() << "no InvertedElement";
  } catch (const InvertedElement& fault) {
    EXPECT_LT(fault.jacobian_determinant(), 0.0);
    EXPECT_EQ(fault.element(), -1);
    const InvertedElement located = fault.located(7, 86400.0);
    EXPECT_EQ(located.element(), 7);
    EXPECT_EQ(located.jacobian_determinant(), fault.jacobian_determinant());
    const std::string message = located.what();
    EXPECT_NE(message.find("inverted element 7: Jacobian determinant -"), std::string::npos) << message;
    EXPECT_NE(message.find("from t = 86400 s (1 d)"), std::string::npos) << message;
  }
}

// J = [K, -Q; Q^T, C] with K = [4 1; 1 3], Q = [1; 2]: the LDL^T of the sign-flipped matrix
// solves J for a definite C (then its inertia is one negative pivot), for C = 0 (the undrained
// step) and for a C of the wrong sign, to round-off of a dense LU.
TEST(FemMixedSystemSolver, SolvesDefiniteZeroAndIndefinitePressureBlocks) {
  const auto solve = [](double c) {
    Eigen::Matrix3d J;
    J << 4, 1, -1, 1, 3, -2, 1, 2, c;
    MixedSystemSolver solver;
    solver.set_equation_signs(Eigen::Vector3d(1, 1, -1));
    EXPECT_TRUE(solver.factorize(J.sparseView())) << "C = " << c;
    const Eigen::Vector3d b(1.0, -2.0, 0.5);
    EXPECT_LT((solver.solve(b) - J.fullPivLu().solve(b)).norm(), 1e-12) << "C = " << c;
    return solver.negative_pivots();
  };
  EXPECT_EQ(solve(0.5), 1);
  solve(0.0);
  solve(-5.0);
}

}  // namespace
}  // namespace suffusion::fem
