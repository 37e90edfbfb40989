// RVE sample preparation (thesis §3.2.2) and the strain-controlled drained triaxial test of the
// DEM, on a small gap-graded sample (40 coarse grains 1.8-2.0 mm, fines 0.60-0.66 mm, 25 %
// fines by mass; the size ratio is 3 instead of 6 to keep the test short):
// - dispersal: no overlaps, inside the box, the fines content met to within one fine grain,
//   the same sample from the same seed;
// - each stage ends with its servoed stresses within 2 % of their targets and the sample at
//   rest (unbalanced-force ratio <= 0.01, kinetic / elastic energy <= 1e-3), checked on the
//   final state independently of the stage loop, and the void ratio within the scatter of the
//   samples of 10 seeds;
// - the consolidation is isotropic at sigma_r and the loading follows it (thesis §3.2.1): a
//   preparation to (sigma_r, sigma_a) and one to sigma_r alone hold the same grains, bit for
//   bit, when their consolidation ends (the paired design of the stress-state scenes);
// - a stage that cannot converge stops with a message naming it;
// - the gravity balance ends once the fines have settled: continued for one more settling
//   window, the coordination number of its end changes by at most the tolerance (1 %), where
//   the same balance judged without the settling ends with the fines still finding their places
//   (the coordination number rising by more than that in one more window);
// - frictionless grains during the preparation pack a clearly denser sample;
// - triaxial: the lateral stress held within 5 % of sigma_r, the drained path
//   p' = sigma_r + q / 3 (exact from the wall stresses, to 1e-9), the void ratio consistent with
//   the volumetric strain e = (1 + e0)(1 - eps_v) - 1 (to 1e-9), and q rising from zero.
#include <gtest/gtest.h>

#include <cmath>
#include <memory>

#include "suffusion/dem/cuboid_sample.hpp"
#include "suffusion/dem/grain_dispersal.hpp"
#include "suffusion/dem/sample_preparation.hpp"
#include "suffusion/dem/triaxial_test.hpp"

namespace suffusion::dem {
namespace {

constexpr double pi = 3.141592653589793238462643383279502884;

Grading small_grading() {
  Grading g;
  g.fine_diameter_min_m = 0.60e-3;
  g.fine_diameter_max_m = 0.66e-3;
  g.coarse_grains = 40;
  return g;
}

DemSystem dispersed_system(std::uint64_t seed = 1) {
  DispersedSample sample = disperse_grains(small_grading(), 0.17, 80.0 / 15.0, seed);
  Material wall;
  wall.young_modulus_Pa = 1e10;  // thesis Table 3.2
  wall.friction = 0.0;
  DemSettings settings;
  settings.time_step_s = 1e-6;
  return DemSystem(std::move(sample.particles), cuboid_walls(sample.lower_m, sample.upper_m), Material{}, wall,
                   settings);
}

PreparationSettings preparation() {
  PreparationSettings s;
  s.axial_stress_Pa = 75e3;  // thesis Table 3.1 T2-D1-CP50-1: sigma_a / sigma_r = 1.5
  s.radial_stress_Pa = 50e3;
  s.criteria.check_interval = 500;
  return s;
}

// The walls of preparation(), servoed to its targets as in its loading and gravity balance.
StageTarget loaded_target() {
  StageTarget target;
  target.stress_Pa = {50e3, 50e3, 75e3};
  target.servoed.setConstant(true);
  return target;
}

TEST(GrainDispersal, NoOverlapsInsideTheBoxFinesContentMet) {
  const Grading g = small_grading();
  const DispersedSample a = disperse_grains(g, 0.17, 80.0 / 15.0, 7);
  const Particles& p = a.particles;
  double fines = 0.0, solids = 0.0, largest_fine = 0.0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    const double v = 4.0 / 3.0 * pi * std::pow(p.radius_m[i], 3);
    solids += v;
    if (p.grain[i] == Grain::fine) {
      fines += v;
      largest_fine = std::max(largest_fine, v);
    }
    for (int k = 0; k < 3; ++k) {
      ASSERT_GE(p.position_m[i][k] - p.radius_m[i], a.lower_m[k]);
      ASSERT_LE(p.position_m[i][k] + p.radius_m[i], a.upper_m[k]);
    }
    for (std::size_t j = 0; j < i; ++j) {
      ASSERT_GE((p.position_m[i] - p.position_m[j]).norm(), p.radius_m[i] + p.radius_m[j]);
    }
  }
  EXPECT_NEAR(solids, a.solid_volume_m3, 1e-12 * solids);
  EXPECT_NEAR(fines / solids, g.fines_content, largest_fine / solids);
  EXPECT_NEAR(solids / (a.upper_m - a.lower_m).prod(), 0.17, 1e-12);

  const DispersedSample b = disperse_grains(g, 0.17, 80.0 / 15.0, 7);
  EXPECT_EQ(b.particles.position_m, a.particles.position_m);
  EXPECT_NE(disperse_grains(g, 0.17, 80.0 / 15.0, 8).particles.position_m, a.particles.position_m);
}

TEST(GrainDispersal, RefusesBadGradingsAndOverfullBoxes) {
  Grading g = small_grading();
  g.fine_diameter_max_m = 1.9e-3;
  EXPECT_THROW(disperse_grains(g, 0.17, 5.0, 1), std::invalid_argument);
  EXPECT_THROW(disperse_grains(small_grading(), 0.6, 5.0, 1), std::invalid_argument);
  Grading h = small_grading();
  h.fines_content = 1.0;
  EXPECT_THROW(disperse_grains(h, 0.17, 5.0, 1), std::invalid_argument);
}

// One prepared sample shared by the tests below (preparing it is the expensive part).
class PreparedSample : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    system_ = std::make_unique<DemSystem>(dispersed_system());
    ends_ = prepare_sample(*system_, preparation(), PreparationStage::precompression,
                           [](PreparationStage stage, const EquilibriumCheck& check) {
                             if (stage == PreparationStage::consolidation && check.met()) {
                               consolidated_positions_ = system_->particles().position_m;
                             }
                             if (stage == PreparationStage::loading && check.met()) {
                               loaded_ = std::make_unique<DemSystem>(*system_);
                             }
                           });
  }
  static void TearDownTestSuite() {
    system_.reset();
    loaded_.reset();
  }
  static std::unique_ptr<DemSystem> system_;
  static std::unique_ptr<DemSystem> loaded_;  // at the end of the loading, before the gravity balance
  static std::vector<StageEnd> ends_;
  static std::vector<Eigen::Vector3d> consolidated_positions_;  // at the end of the consolidation
};
std::unique_ptr<DemSystem> PreparedSample::system_;
std::unique_ptr<DemSystem> PreparedSample::loaded_;
std::vector<StageEnd> PreparedSample::ends_;
std::vector<Eigen::Vector3d> PreparedSample::consolidated_positions_;

TEST_F(PreparedSample, EveryStageEndsOnTargetAndAtRest) {
  ASSERT_EQ(ends_.size(), 4u);
  EXPECT_EQ(ends_[0].stage, PreparationStage::precompression);
  EXPECT_NEAR(ends_[0].check.stress_Pa.z(), 10e3, 0.02 * 10e3);
  EXPECT_EQ(ends_[1].stage, PreparationStage::consolidation);  // isotropic at sigma_r
  for (int axis = 0; axis < 3; ++axis) EXPECT_NEAR(ends_[1].check.stress_Pa[axis], 50e3, 0.02 * 50e3) << axis;
  EXPECT_EQ(ends_[2].stage, PreparationStage::loading);
  EXPECT_NEAR(ends_[2].check.stress_Pa.z(), 75e3, 0.02 * 75e3);
  EXPECT_EQ(ends_[3].stage, PreparationStage::gravity_balance);
  for (const StageEnd& end : ends_) {
    EXPECT_TRUE(end.check.met()) << stage_name(end.stage);
    EXPECT_LE(end.check.unbalanced_force_ratio, 0.01);
    EXPECT_LE(end.check.kinetic_energy_ratio, 1e-3);
  }
  // The final state, judged afresh.
  const EquilibriumCheck now = check_equilibrium(*system_, loaded_target(), preparation().criteria, 0.0);
  EXPECT_TRUE(now.met());
  EXPECT_NEAR(now.stress_Pa.x(), 50e3, 1e3);
  EXPECT_NEAR(now.stress_Pa.y(), 50e3, 1e3);
  EXPECT_NEAR(now.stress_Pa.z(), 75e3, 1.5e3);
  EXPECT_EQ(system_->gravity(), Eigen::Vector3d(0.0, 0.0, -9.81));
  // The void ratio within the scatter over samples: seeds 1-10 give 0.687 (this one) to 0.762,
  // mean 0.720, standard deviation 0.024; accepted: the mean +- 4 standard deviations.
  const double e = cuboid_void_ratio(*system_);
  EXPECT_GT(e, 0.62);
  EXPECT_LT(e, 0.82);
}

TEST_F(PreparedSample, DrainedTriaxialFollowsItsStressPath) {
  DemSystem system = *system_;
  const double e0 = cuboid_void_ratio(system);
  TriaxialSettings settings;
  settings.radial_stress_Pa = 50e3;
  settings.final_axial_strain = 0.03;
  settings.output_interval = 2000;
  std::vector<TriaxialState> path;
  run_triaxial_test(system, settings, triaxial_reference(system), [&](const TriaxialState& s) { path.push_back(s); });
  ASSERT_GT(path.size(), 5u);
  EXPECT_EQ(path.front().axial_strain, 0.0);
  EXPECT_GE(path.back().axial_strain, 0.03);
  for (const TriaxialState& s : path) {
    EXPECT_NEAR(s.mean_stress_Pa, s.radial_stress_Pa + s.deviatoric_stress_Pa / 3.0, 1e-9 * s.mean_stress_Pa);
    EXPECT_NEAR(s.void_ratio, (1.0 + e0) * (1.0 - s.volumetric_strain) - 1.0, 1e-9);
    if (s.axial_strain > 0.005) {
      EXPECT_NEAR(s.radial_stress_Pa, 50e3, 0.05 * 50e3) << s.axial_strain;
    }
  }
  // Loaded from sigma_a = 75 kPa: q starts near 25 kPa and the sample stiffens against it.
  EXPECT_NEAR(path.front().deviatoric_stress_Pa, 25e3, 1.5e3);
  EXPECT_GT(path.back().deviatoric_stress_Pa, path.front().deviatoric_stress_Pa + 10e3);
}

// How much the coordination number changes when the system runs on for `duration_s` under
// gravity, the walls holding the targets (an independent look, not the stage's own judgement).
double coordination_change_over(DemSystem& system, double duration_s) {
  EquilibriumCriteria criteria = preparation().criteria;
  criteria.min_time_s = duration_s;
  const double before = mean_coordination(system);
  EXPECT_TRUE(run_to_equilibrium(system, loaded_target(), criteria).met());
  return std::fabs(mean_coordination(system) - before) / before;
}

TEST_F(PreparedSample, TheGravityBalanceEndsOnceTheFinesHaveSettled) {
  const PreparationSettings settings = preparation();
  const double window_s = settings.gravity_balance_settling_window_s;
  const double tolerance = settings.criteria.settling_tolerance;
  ASSERT_GT(window_s, 0.0);
  const StageEnd& balance = ends_[3];
  ASSERT_EQ(balance.stage, PreparationStage::gravity_balance);
  EXPECT_TRUE(balance.check.settled);
  EXPECT_LE(balance.check.settling.relative_change, tolerance);
  EXPECT_GE(balance.check.stage_time_s, window_s);
  DemSystem settled = *system_;
  EXPECT_LE(coordination_change_over(settled, window_s), tolerance);

  // The same balance with the skeleton's criteria alone.
  ASSERT_TRUE(loaded_);
  DemSystem unsettled = *loaded_;
  PreparationSettings skeleton_only = settings;
  skeleton_only.gravity_balance_settling_window_s = 0.0;
  const std::vector<StageEnd> ends =
      prepare_sample(unsettled, skeleton_only, PreparationStage::gravity_balance);
  ASSERT_EQ(ends.size(), 1u);
  EXPECT_LT(ends[0].check.stage_time_s, balance.check.stage_time_s);
  EXPECT_GT(coordination_change_over(unsettled, window_s), tolerance);
}

// Frictionless grains during the preparation pack toward random close packing, grains at
// the test's friction stay near random loose packing: for spheres these differ by about 0.2 in
// void ratio (0.56 against 0.8 for one size), so the dense sample must be clearly denser.
TEST_F(PreparedSample, AFrictionlessPreparationPacksADenserSample) {
  DemSystem system = dispersed_system();
  PreparationSettings settings = preparation();
  settings.grain_friction = 0.0;
  const std::vector<StageEnd> ends = prepare_sample(system, settings);
  for (const StageEnd& end : ends) EXPECT_TRUE(end.check.met()) << stage_name(end.stage);
  EXPECT_EQ(system.sphere_friction(), 0.0);           // the stages' friction until the caller's test
  EXPECT_EQ(system_->sphere_friction(), Material{}.friction);  // none given: the system's own
  EXPECT_LT(cuboid_void_ratio(system), cuboid_void_ratio(*system_) - 0.05);
}

// The isotropic preparation to sigma_r, without gravity, runs precompression and consolidation
// only; it ends where the anisotropic one's consolidation ended, bit for bit.
TEST_F(PreparedSample, ItsConsolidationIsTheIsotropicSampleOfTheSameSeed) {
  DemSystem system = dispersed_system();
  PreparationSettings isotropic = preparation();
  isotropic.axial_stress_Pa = isotropic.radial_stress_Pa;
  isotropic.gravity_m_s2 = 0.0;
  ASSERT_EQ(preparation_stages(isotropic),
            (std::vector<PreparationStage>{PreparationStage::precompression, PreparationStage::consolidation}));
  prepare_sample(system, isotropic);
  ASSERT_FALSE(consolidated_positions_.empty());
  EXPECT_EQ(system.particles().position_m, consolidated_positions_);
}

TEST(SamplePreparation, TheLoadingStageRunsWhereTheTargetsDifferFromTheIsotropicStress) {
  PreparationSettings s = preparation();  // sigma_a 75 kPa, sigma_r 50 kPa
  using Stage = PreparationStage;
  EXPECT_EQ(preparation_stages(s),
            (std::vector<Stage>{Stage::precompression, Stage::consolidation, Stage::loading, Stage::gravity_balance}));
  s.axial_stress_Pa = 50e3;
  EXPECT_EQ(preparation_stages(s), (std::vector<Stage>{Stage::precompression, Stage::consolidation, Stage::gravity_balance}));
  s.isotropic_stress_Pa = 40e3;  // consolidated below the targets, then loaded to them
  EXPECT_EQ(preparation_stages(s),
            (std::vector<Stage>{Stage::precompression, Stage::consolidation, Stage::loading, Stage::gravity_balance}));
}

TEST(SamplePreparation, AStageThatCannotConvergeStopsWithItsName) {
  DemSystem system = dispersed_system();
  PreparationSettings s = preparation();
  s.criteria.max_time_s = 1e-3;  // far too short to compress the dispersed grains
  try {
    prepare_sample(system, s);
    FAIL() << "no error";
  } catch (const std::runtime_error& error) {
    EXPECT_NE(std::string(error.what()).find("precompression stage did not reach equilibrium"), std::string::npos)
        << error.what();
  }
}

}  // namespace
}  // namespace suffusion::dem
