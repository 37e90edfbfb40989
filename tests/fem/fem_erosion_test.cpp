// The five-field erosion model on a soil column with downward seepage toward an outflow
// boundary that discharges fines (a seepage point in one dimension):
//  - fines are conserved: attached + fluidised + discharged = initial, relative error <= 1e-8
//    at every step (the discrete equations conserve them exactly; the error is Newton's);
//  - where fines erode the porosity rises and f_c falls, never below f_rhs;
//  - the eroded fines leave through the outflow boundary;
//  - a point history of the wrong size is refused with a message that names the sizes.
#include <gtest/gtest.h>

#include <iostream>
#include <stdexcept>
#include <string>
#include <vector>

#include "suffusion/fem/erosion_model.hpp"

namespace suffusion::fem {
namespace {

ErosionMaterial column_material() {
  ErosionMaterial m;
  m.skeleton = {3.0e7, 0.3};
  m.permeability = {PermeabilityLaw::porosity, 7.5e-5, 0.0, 3.0, 2.0};
  // lambda_e so that n_hat is about 1e-5 1/s at the column's flux (1.5e-4 m/s): f_c reaches
  // f_rhs in about a day.
  m.erosion = {4.0e3, 2.0, 0.5, 30.0e3, 0.2};
  m.initial_porosity = 0.375;
  m.initial_fines_content = 0.4;
  m.fines_dispersion_m2_s = 1e-6;
  m.dispersivity_m = 0.1;  // element Peclet number 1.25
  return m;
}

struct Column {
  ErosionModel model;
  explicit Column(const ErosionMaterial& m) : model(rectangle_mesh({1.0, 1.0, 2, 8, 1.0, 1.0}), m, 2) {
    model.fix_displacement("bottom", 0);
    model.fix_displacement("bottom", 1);
    model.fix_displacement("left", 0);
    model.fix_displacement("right", 0);
    model.fix_pressure("top", 0.0);
    model.fix_pressure("bottom", -2.0e4);  // head 2 m below the top's: i = 2 downward
    model.set_fines_outflow("bottom");
    model.add_traction("top", Eigen::Vector2d(0.0, -5e4));  // the load the initial stress carries
    model.set_initial_effective_stress([](const Eigen::Vector2d&) {
      return InitialStress{Eigen::Vector3d(-5e4, -5e4, 0.0), -5e4};
    });
  }
};

// A point history that does not fit the mesh (another mesh, or an older version's checkpoint
// with fewer values a point) is refused with the counts, and the model keeps its own.
TEST(FemErosion, RestoringAPointHistoryOfTheWrongSizeNamesTheSizes) {
  Column c(column_material());
  const std::vector<double> saved = c.model.point_history();
  ASSERT_EQ(saved.size(), 16u * 9u * 28u);  // 2 x 8 elements, 9 points, 28 values
  const std::vector<double> older(16u * 9u * 25u, 0.0);
  try {
    c.model.restore_point_history(older, 0);
    FAIL() << "accepted a history of the wrong size";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("has 3600 values, the mesh needs 4032 (28 per Gauss point"), std::string::npos)
        << e.what();
  }
  EXPECT_EQ(c.model.point_history(), saved);
}

TEST(FemErosion, FinesAreConservedAndErosionRaisesPorosity) {
  const ErosionMaterial m = column_material();
  Column column(m);
  const ErosionNewtonSettings newton;  // the default tolerance, 1e-11 per field
  column.model.step(0.0, newton);  // the undrained response to the head difference
  // Adaptive steps from 1 s: the first drained steps carry the seepage transient, whose flux
  // near the outflow is many times the steady one.
  const AdaptiveStepSettings steps{1.0, 1e-3, 3000.0, 2.0, 0.5, 5};
  double worst = 0.0;
  int count = 0;
  advance(column.model, 1.2e5, steps.initial_dt_s, steps, newton, [&](const ErosionStepReport&, double, double) {
    worst = std::max(worst, std::abs(column.model.fines().relative_error()));
    ++count;
  });
  EXPECT_GT(count, 40);
  const FinesBudget b = column.model.fines();
  std::cout << "fines conservation: largest relative error " << worst << " over " << count << " steps; attached "
            << b.attached_m2 / b.initial_m2 << ", fluidised " << b.fluidised_m2 / b.initial_m2 << ", discharged "
            << b.discharged_m2 / b.initial_m2 << " of the initial fines\n";
  EXPECT_LE(worst, 1e-8) << "attached + fluidised + discharged vs initial";
  EXPECT_GT(b.discharged_m2, 0.01 * b.initial_m2) << "fines must leave through the outflow boundary";
  EXPECT_LT(b.attached_m2, 0.8 * b.initial_m2) << "a quarter of the fines must have eroded";

  const Mesh& mesh = column.model.mesh();
  const std::vector<bool> corner = mesh.corner_nodes();
  for (std::size_t n = 0; n < mesh.node_count(); ++n) {
    if (!corner[n]) continue;
    EXPECT_GT(column.model.value(static_cast<int>(n), porosity), m.initial_porosity + 0.01) << "node " << n;
  }
  for (int e = 0; e < static_cast<int>(mesh.element_count()); ++e) {
    const ErosionPointFields f = column.model.point_fields(e, Eigen::Vector2d::Zero());
    EXPECT_LT(f.fines_content, m.initial_fines_content - 0.02) << "element " << e;
    EXPECT_GE(f.fines_content, m.erosion.residual_fines_content) << "element " << e;
    EXPECT_GT(f.permeability_m_s, m.permeability.initial_m_s) << "element " << e;
  }
}

// Newton's systems solved by GMRES preconditioned with a kept factorisation (the default)
// reach the state of a factorisation at every iteration: both converge to the same residual
// tolerance, so the states agree to that tolerance times the conditioning, far below what the
// physics resolves; the Krylov run factorises in fewer than a third of its iterations.
TEST(FemErosion, KrylovSolvesWithAKeptFactorisationReachTheDirectSolvesState) {
  struct Run {
    Eigen::VectorXd unknowns;
    int iterations = 0, factorisations = 0, krylov_iterations = 0;
  };
  auto run = [](const ErosionNewtonSettings& newton) {
    Column column(column_material());
    column.model.step(0.0, newton);
    const AdaptiveStepSettings steps{1.0, 1e-3, 3000.0, 2.0, 0.5, 5};
    Run r;
    advance(column.model, 2.0e4, steps.initial_dt_s, steps, newton, [&](const ErosionStepReport& s, double, double) {
      r.iterations += s.iterations;
      r.factorisations += s.factorisations;
      r.krylov_iterations += s.krylov_iterations;
    });
    r.unknowns = column.model.unknowns();
    return r;
  };
  ErosionNewtonSettings direct;
  direct.krylov.max_iterations = 0;
  const Run d = run(direct), k = run({});
  std::cout << "direct: " << d.iterations << " Newton iterations, " << d.factorisations << " factorisations; Krylov: "
            << k.iterations << " Newton iterations, " << k.factorisations << " factorisations, "
            << k.krylov_iterations << " GMRES iterations\n";
  EXPECT_EQ(d.factorisations, d.iterations);
  EXPECT_EQ(d.krylov_iterations, 0);
  EXPECT_LT(3 * k.factorisations, k.iterations);
  EXPECT_LE(k.iterations, d.iterations + d.iterations / 5) << "inexact solves may cost Newton a few iterations";
  const Eigen::VectorXd difference = (k.unknowns - d.unknowns).cwiseAbs();
  // Per field, relative to the field's largest value.
  Column layout(column_material());
  const DofMap& dofs = layout.model.dofs();
  const Mesh& mesh = layout.model.mesh();
  const std::vector<bool> corner = mesh.corner_nodes();
  const std::pair<ErosionField, const char*> fields[] = {{pore_pressure, "p_w"}, {porosity, "phi"}, {concentration, "c"}};
  for (const auto& [f, name] : fields) {
    double largest = 0.0, worst = 0.0;
    for (std::size_t n = 0; n < mesh.node_count(); ++n) {
      if (!corner[n]) continue;
      const int dof = dofs.corner(static_cast<int>(n), f);
      largest = std::max(largest, std::abs(d.unknowns[dof]));
      worst = std::max(worst, difference[dof]);
    }
    std::cout << name << ": largest difference " << worst / largest << " of the field's largest value\n";
    EXPECT_LE(worst, 1e-8 * largest) << name;
  }
}

// With suffusion strains (the critical-state model's strains at constant stress, Table 7.1),
// the eroding column compacts: its top settles by more than the seepage forces alone make it.
TEST(FemErosion, SuffusionStrainsSettleTheErodingColumn) {
  auto settlement_of_top = [](bool suffusion_strains) {
    Column column(column_material());
    if (suffusion_strains) column.model.enable_suffusion_strains(thesis_table_7_1_critical_state());
    column.model.step(0.0);
    const AdaptiveStepSettings steps{1.0, 1e-3, 3000.0, 2.0, 0.5, 5};
    advance(column.model, 6.0e4, steps.initial_dt_s, steps, {});
    const int top = column.model.mesh().node_group("top").front();
    return -column.model.displacement_m(top, 1);
  };
  const double elastic = settlement_of_top(false), eroded = settlement_of_top(true);
  std::cout << "top settlement: " << elastic * 1e3 << " mm (seepage forces), " << eroded * 1e3
            << " mm (with suffusion strains)\n";
  EXPECT_GT(eroded, elastic + 1e-4) << "erosion must compact the column by more than 0.1 mm";
}

}  // namespace
}  // namespace suffusion::fem
