// The critical-state skeleton of the erosion model (critical_state_skeleton.hpp) under loading:
// one Q8 element in drained plane-strain compression (all pore pressures held at zero, so no
// seepage and no erosion), the lateral stress held by a traction, the top pushed down in
// steps. The whole FEM path (assembly, Newton, constraints, the point updates and tangents)
// against an independent point integration of the predictor's stress_increment
// (critical_state_tensor.hpp) with the same strain steps: forward Euler in the stress, the
// lateral strain solved from a constant lateral stress, e following the volume, the stress held to the peak strength. They agree to
// round-off (tolerance 1e-9 of the stresses). And the model's behaviour in that test (thesis
// §6.6): a dense sample peaks, softens and, after contracting, dilates; a loose one hardens and
// contracts throughout; the dense one mobilises the higher stress ratio.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include <Eigen/Dense>

#include "suffusion/fem/critical_state_skeleton.hpp"
#include "suffusion/fem/erosion_model.hpp"
#include "suffusion/predictor/critical_state_tensor.hpp"

namespace suffusion::fem {
namespace {

constexpr double lateral_Pa = 1.0e5, fines_content = 0.35, strain_step = 2.0e-4;
constexpr int steps = 60;

struct PathPoint {
  double vertical_Pa, lateral_strain, volumetric_strain, stress_ratio;  // tension-positive stress, strains
  double mobilised_strength = 0.0;  // eta / M_p (the model's path only)
};

ErosionMaterial material(double porosity) {
  ErosionMaterial m;
  m.skeleton = {4.5e7, 0.35};
  m.permeability = {PermeabilityLaw::porosity, 1e-4, 0.0, 3.0, 2.0};
  m.erosion = {2.5e3, 2.0, 0.5, 30.0e3, 0.2};
  m.initial_porosity = porosity;
  // f_c0: what the skeleton's fines content starts at (no erosion here).
  m.initial_fines_content = fines_content;
  return m;
}

// q / p' of a plane-strain stress state given tension positive.
double stress_ratio(const Eigen::Vector3d& s, double zz) {
  Eigen::Matrix3d sigma;
  sigma << -s[0], -s[2], 0.0, -s[2], -s[1], 0.0, 0.0, 0.0, -zz;
  const StressInvariants inv = invariants(sigma);
  return inv.deviatoric_stress_Pa / inv.mean_stress_Pa;
}

std::vector<PathPoint> fem_path(double porosity) {
  RectangleMeshSpec spec;  // one 1 m element
  ErosionModel model(rectangle_mesh(spec), material(porosity));
  model.fix_displacement("left", 0);
  model.fix_displacement("bottom", 1);
  model.fix_displacement("top", 1);
  for (const char* side : {"left", "right", "bottom", "top"}) model.fix_pressure(side, 0.0);
  model.add_traction("right", Eigen::Vector2d(-lateral_Pa, 0.0));
  model.add_traction("top", Eigen::Vector2d(0.0, -lateral_Pa));  // balanced by the top's reaction
  model.set_initial_effective_stress([](const Eigen::Vector2d&) {
    return InitialStress{Eigen::Vector3d(-lateral_Pa, -lateral_Pa, 0.0), -lateral_Pa};
  });
  model.enable_critical_state_skeleton(thesis_table_7_1_critical_state());
  std::vector<PathPoint> path;
  const int corner = model.mesh().node_group("right").front();
  for (int k = 1; k <= steps; ++k) {
    model.prescribe_displacement("top", 1, -strain_step * k);
    model.step(1.0);
    const PointStressState s = model.effective_stress(0, 4);  // the centre (uniform anyway)
    const double lateral_strain = model.displacement_m(corner, 0);  // width 1 m
    const ErosionPointFields f = model.point_fields(0, gauss_square(3)[4].xi);
    const double mobilised = mobilised_strength(thesis_table_7_1_critical_state(),
                                                compression_tensor(s.in_plane_Pa, s.out_of_plane_Pa),
                                                f.porosity / (1.0 - f.porosity), f.fines_content, 0.0);
    path.push_back({s.in_plane_Pa[1], lateral_strain, -(lateral_strain - strain_step * k),
                    stress_ratio(s.in_plane_Pa, s.out_of_plane_Pa), mobilised});
  }
  return path;
}

// The same path at a point: compression-positive stress, strain increments d = diag(dx, -step, 0)
// (tension positive) with dx chosen so that sigma_xx ends at the lateral stress (the increment
// is linear in d).
std::vector<PathPoint> point_path(double porosity) {
  const CriticalStateParams params = thesis_table_7_1_critical_state();
  Eigen::Matrix3d sigma = lateral_Pa * Eigen::Matrix3d::Identity();  // compression positive
  const double e0 = porosity / (1.0 - porosity);
  double ex = 0.0, ey = 0.0;
  std::vector<PathPoint> path;
  for (int k = 1; k <= steps; ++k) {
    const double void_ratio = (1.0 + e0) * (1.0 + ex + ey) - 1.0;  // (1 - phi) J = 1 - phi_0
    auto increment = [&](double dx, double dy) {  // tension-positive strain in, stress out
      Eigen::Matrix3d d = Eigen::Matrix3d::Zero();
      d(0, 0) = -dx;
      d(1, 1) = -dy;
      return stress_increment(params, sigma, void_ratio, fines_content, d);
    };
    const double by_x = increment(1.0, 0.0)(0, 0), by_y = increment(0.0, 1.0)(0, 0);
    // sigma_xx ends at the lateral stress: by_x dx + by_y (-step) = lateral - sigma_xx (nonzero
    // after a step that held the stress to the peak strength).
    const double dx = (by_y * strain_step + lateral_Pa - sigma(0, 0)) / by_x;
    ex += dx;
    ey -= strain_step;
    // Held to the peak strength at the step's end state, as the model's points are.
    sigma = within_peak_strength(params, sigma + increment(dx, -strain_step), (1.0 + e0) * (1.0 + ex + ey) - 1.0,
                                 fines_content, ErosionMaterial{}.minimum_mean_stress_Pa);
    const Eigen::Vector3d s(-sigma(0, 0), -sigma(1, 1), -sigma(0, 1));
    path.push_back({s[1], ex, -(ex + ey), stress_ratio(s, -sigma(2, 2))});
  }
  return path;
}

double critical_porosity() {
  const double e_c = critical_void_ratio(thesis_table_7_1_critical_state(), SoilState{0.6, fines_content, lateral_Pa, 0.0});
  return e_c / (1.0 + e_c);
}

TEST(FemCriticalStateSkeleton, PlaneStrainCompressionFollowsThePointIntegration) {
  for (const double porosity : {critical_porosity() - 0.05, critical_porosity() + 0.02}) {
    const std::vector<PathPoint> fem = fem_path(porosity), point = point_path(porosity);
    int held_steps = 0;
    for (int k = 0; k < steps; ++k) {
      const auto i = static_cast<std::size_t>(k);
      ASSERT_LE(fem[i].mobilised_strength, 1.0 + 1e-12) << "porosity " << porosity << ", step " << k;
      if (fem[i].mobilised_strength > 1.0 - 1e-12) ++held_steps;
      // Relative to the stress: Newton's tolerance is relative to the equations' scale.
      ASSERT_NEAR(fem[i].vertical_Pa, point[i].vertical_Pa, 1e-9 * std::abs(point[i].vertical_Pa))
          << "porosity " << porosity << ", step " << k;
      ASSERT_NEAR(fem[i].lateral_strain, point[i].lateral_strain, 1e-9) << "porosity " << porosity << ", step " << k;
    }
    // The dense sample's forward-Euler steps overshoot its peak and are held to it.
    if (porosity < critical_porosity()) {
      EXPECT_GT(held_steps, 0);
    }
  }
}

TEST(FemCriticalStateSkeleton, DenseSamplesDilateAndLooseOnesContract) {
  const std::vector<PathPoint> dense = fem_path(critical_porosity() - 0.05), loose = fem_path(critical_porosity() + 0.02);
  double dense_most = 0.0, dense_ratio = 0.0, loose_ratio = 0.0;  // volumetric strain: compaction positive
  for (std::size_t k = 0; k < dense.size(); ++k) {
    dense_most = std::max(dense_most, dense[k].volumetric_strain);
    dense_ratio = std::max(dense_ratio, dense[k].stress_ratio);
    loose_ratio = std::max(loose_ratio, loose[k].stress_ratio);
    if (k > 0) {
      EXPECT_GE(loose[k].volumetric_strain, loose[k - 1].volumetric_strain) << "the loose sample contracts, step " << k;
    }
  }
  // Measured over the 1.2 % of vertical strain: dense, q/p' peaks at 1.78 and softens to 1.70,
  // the volume contracts by 1.9e-3 and then dilates by 1.0e-4; loose, q/p' rises to 1.48 and
  // the volume contracts throughout (2.9e-3).
  EXPECT_GT(dense_most, 0.0) << "the dense sample first contracts";
  EXPECT_LT(dense.back().volumetric_strain, dense_most - 5e-5) << "then dilates";
  EXPECT_LT(dense.back().stress_ratio, dense_ratio - 0.03) << "and softens after its peak";
  EXPECT_GT(loose.back().stress_ratio, 0.99 * loose_ratio) << "the loose sample hardens to its end";
  EXPECT_GT(dense_ratio, loose_ratio);
}

}  // namespace
}  // namespace suffusion::fem
