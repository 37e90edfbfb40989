// Calibration of the erosion law recovers known parameters (issue: synthetic recovery). Data:
// the thesis Table 6.2 design (i, p, eta; v_f = k_0 i with k_0 = 2.1e-3 m/s) run through
// predictor's law with the Table 6.3 parameters, mass losses every 0.25 s over 8.5 s, plus
// Gaussian noise of 0.002 (0.2 % of the fines). Fitted back as the thesis does (Eq 6.2 to the
// final losses, then Eq 6.1 to the curves) from a start far from the truth, for 4 noise seeds:
// all 36 estimates (6 of Eq 6.2 and 3 of Eq 6.1 per seed) within 3 standard errors of their
// true values, and at least 30 within 2 (about 95 % expected, 33 measured; fewer than 30 has
// probability 0.1 % for 36 independent estimates, binomial). The joint fit of all nine to the
// curves, from the staged result, brings the residual down to the noise (5 %).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <fstream>

#include "suffusion/common/run_file.hpp"
#include "suffusion/training/erosion_fit.hpp"
#include "suffusion/training/run_cases.hpp"
#include "synthetic_erosion.hpp"
#include "temp_dir.hpp"

namespace suffusion::training {
namespace {

TEST(ErosionFit, RecoversTheParametersOfSyntheticRunsWithinTheirIntervals) {
  const ThesisErosionParams truth = thesis_table_6_3_cfd_dem();
  const ThesisErosionParams start = testing::far_start(truth);
  int within_two = 0, count = 0;
  for (unsigned seed = 1; seed <= 4; ++seed) {
    const std::vector<ErosionCase> cases = testing::synthetic_erosion_cases(truth, 0.002, seed);
    const ErosionFit finals = fit_erosion_law(cases, ErosionFitTarget::final_losses, start);
    const ErosionFit curves = fit_erosion_law(cases, ErosionFitTarget::time_curves, finals.params);
    ASSERT_EQ(finals.fitted.size(), 6u) << "seed " << seed;
    ASSERT_EQ(curves.fitted.size(), 3u) << "seed " << seed;
    for (const ErosionFit* fit : {&finals, &curves}) {
      for (const FittedParameter& f : fit->fitted) {
        const double t = parameter_value(truth, f.parameter);
        const double z = (f.value - t) / f.standard_error;
        std::printf("seed %u %-8s %12.5g +- %-10.3g (true %10.5g, z %+.2f)%s\n", seed, parameter_name(f.parameter), f.value,
                    f.standard_error, t, z, f.at_bound ? " AT BOUND" : "");
        EXPECT_LT(std::fabs(z), 3.0) << parameter_name(f.parameter) << ", seed " << seed;
        EXPECT_FALSE(f.at_bound) << parameter_name(f.parameter);
        within_two += std::fabs(z) < 2.0 ? 1 : 0;
        ++count;
      }
    }
    // The staged fit leaves the finals' noise in Eq 6.2; fitting all nine to the curves from it
    // comes down to the noise itself.
    const ErosionFit joint = fit_erosion_law(cases, ErosionFitTarget::joint, curves.params);
    std::printf("seed %u: rms residual of the curves %.5f staged, %.5f joint (noise 0.002)\n", seed, curves.rms_residual,
                joint.rms_residual);
    EXPECT_LE(joint.rms_residual, curves.rms_residual * (1.0 + 1e-9));
    EXPECT_LT(joint.rms_residual, 1.05 * 0.002);
  }
  std::printf("%d of %d estimates within 2 standard errors of the truth\n", within_two, count);
  EXPECT_EQ(count, 36);
  EXPECT_GE(within_two, 30);
}

TEST(ErosionFit, RefusesDataItCannotFit) {
  const ThesisErosionParams truth = thesis_table_6_3_cfd_dem();
  EXPECT_THROW(fit_erosion_law({}, ErosionFitTarget::joint, truth), std::invalid_argument);
  ErosionCase still{"still", {0.0, 50e3, 0.0, 0.85}, {1.0}, {0.0}};
  EXPECT_THROW(fit_erosion_law({still}, ErosionFitTarget::time_curves, truth), std::invalid_argument);
  ErosionCase broken{"broken", {0.01, 50e3, 0.0, 0.85}, {1.0, 2.0}, {0.1, NAN}};
  EXPECT_THROW(fit_erosion_law({broken}, ErosionFitTarget::time_curves, truth), std::invalid_argument);
  ErosionCase one{"one", {0.01, 50e3, 0.0, 0.85}, {1.0, 2.0}, {0.1, 0.12}};
  EXPECT_THROW(fit_erosion_law({one}, ErosionFitTarget::final_losses, truth), std::invalid_argument);  // 1 datum, 6 parameters
  ThesisErosionParams outside = truth;
  outside.rate_coefficient = -1.0;
  EXPECT_THROW(fit_erosion_law({one}, ErosionFitTarget::time_curves, outside), std::invalid_argument);
}

// A parameter fitted by its logarithm that ends on its bound stays inside it, so that the result
// is a valid start of the next fit (the bootstrap refits every resample from the full optimum):
// exp(log(10)) is 10.000000000000002, and a start just past c_e's upper bound of 10 was refused.
TEST(ErosionFit, AParameterOnItsBoundStaysAValidStart) {
  const ThesisErosionParams truth = thesis_table_6_3_cfd_dem();
  const std::vector<ErosionCase> cases = testing::synthetic_erosion_cases(truth, 0.002, 1);
  ThesisErosionParams start = truth;
  start.stress_ratio_exponent = 10.0;  // c_e on the upper bound of its range [0.1, 10]
  LeastSquaresSettings local;
  local.global_evaluations = 0;
  local.local_evaluations = 1;  // the result is then the start itself, through exp(log(.))
  const ErosionFit first = fit_erosion_law(cases, ErosionFitTarget::final_losses, start, local);
  EXPECT_LE(first.params.stress_ratio_exponent, 10.0);
  EXPECT_GE(first.params.stress_ratio_exponent, 0.1);
  EXPECT_NO_THROW(fit_erosion_law(cases, ErosionFitTarget::final_losses, first.params, local));
}

// A local search cut off by its evaluation limit is reported as not converged (train fit then
// writes nothing); with the default limits the recovery fit converges.
TEST(ErosionFit, ReportsAFitThatDidNotConverge) {
  const ThesisErosionParams truth = thesis_table_6_3_cfd_dem();
  const std::vector<ErosionCase> cases = testing::synthetic_erosion_cases(truth, 0.002, 1);
  LeastSquaresSettings cut_off;
  cut_off.global_evaluations = 0;
  cut_off.local_evaluations = 3;
  EXPECT_FALSE(fit_erosion_law(cases, ErosionFitTarget::final_losses, testing::far_start(truth), cut_off).converged);
  EXPECT_TRUE(fit_erosion_law(cases, ErosionFitTarget::final_losses, testing::far_start(truth)).converged);
}

// A run file laid out as `suffusion dem` writes a suffusion test: preparation rows (phase 4,
// the gradient NaN), then the test (phase 5) at a gradient; read back as a case.
std::filesystem::path suffusion_run_file(const testing::TempDir& dir, const std::string& name,
                                         const std::vector<double>& gradients, double fidelity = 1.0,
                                         bool complete = true) {
  const auto file = dir / (name + ".h5");
  RunInfo info;
  info.solver = "dem_ref";
  info.solver_version = "test";
  info.scene = name;
  std::vector<SeriesSpec> series;
  for (const char* s : {"phase", "mass_loss_ratio", "superficial_velocity", "hydraulic_gradient", "mean_stress",
                        "deviatoric_stress"}) {
    series.push_back({s, "-", s});
  }
  RunWriter writer(file, info, series);
  writer.append(0.0, std::vector<double>{4.0, NAN, NAN, NAN, 50e3, 0.0});
  for (std::size_t k = 0; k < gradients.size(); ++k) {
    const double t = 0.1 + 0.01 * static_cast<double>(k);
    writer.append(t, std::vector<double>{5.0, 0.01 * static_cast<double>(k), 0.004 + 0.001 * static_cast<double>(k % 2),
                                         gradients[k], 60e3, 12e3});
  }
  writer.write_summary("fidelity", fidelity, "-", "sample fidelity");
  if (complete) {
    writer.close();
  } else {
    writer.flush();  // as a killed run leaves it: complete = 0
  }
  return file;
}

TEST(ErosionFit, ReadsACaseFromASuffusionRunFile) {
  testing::TempDir dir;
  const ErosionCase c = erosion_case_from_run(suffusion_run_file(dir, "steady", {4.0, 4.0, 4.0, 4.0}), 0.85);
  EXPECT_EQ(c.name, "steady");
  ASSERT_EQ(c.time_s.size(), 4u);
  EXPECT_NEAR(c.time_s[0], 0.0, 1e-15);  // from the test's start
  EXPECT_NEAR(c.time_s[3], 0.03, 1e-15);
  EXPECT_NEAR(c.mass_loss[3], 0.03, 1e-15);
  EXPECT_NEAR(c.conditions.seepage_velocity_m_s, 0.0045, 1e-15);  // the mean
  EXPECT_NEAR(c.conditions.mean_stress_Pa, 60e3, 1e-9);
  EXPECT_NEAR(c.conditions.stress_ratio, 0.2, 1e-15);
  EXPECT_THROW(erosion_case_from_run(suffusion_run_file(dir, "staged", {1.0, 1.1, 1.2, 1.3}), 0.85),
               std::invalid_argument);
  EXPECT_THROW(erosion_case_from_run(dir / "missing.h5", 0.85), std::invalid_argument);
}

// Runs that cannot be fitted together are refused with both files named; a catalogue gives its
// complete runs.
TEST(ErosionFit, RefusesMixedRunsAndReadsCatalogues) {
  testing::TempDir dir;
  const auto a = suffusion_run_file(dir, "a", {4.0, 4.0, 4.0}), b = suffusion_run_file(dir, "b", {2.0, 2.0, 2.0}),
             fine = suffusion_run_file(dir, "fine", {2.0, 2.0, 2.0}, 4.0);
  std::vector<RunCase> runs{run_case_from_file(a, 0.85), run_case_from_file(b, 0.85)};
  EXPECT_EQ(runs[0].fidelity, 1);
  EXPECT_NO_THROW(check_runs_fit_together(runs));
  runs.push_back(run_case_from_file(fine, 0.85));
  try {
    check_runs_fit_together(runs);
    ADD_FAILURE() << "runs of fidelities 1 and 4 fitted together";
  } catch (const std::invalid_argument& error) {
    const std::string message = error.what();
    EXPECT_NE(message.find("runs of different fidelities cannot be fitted together"), std::string::npos) << message;
    EXPECT_NE(message.find(fine.string() + " has 4"), std::string::npos) << message;
  }
  EXPECT_THROW(check_runs_fit_together({}), std::invalid_argument);
  // An interrupted run, and a run whose test has no gradient (a triaxial test), are refused.
  EXPECT_THROW(run_case_from_file(suffusion_run_file(dir, "killed", {4.0, 4.0, 4.0}, 1.0, false), 0.85),
               std::invalid_argument);
  EXPECT_THROW(run_case_from_file(suffusion_run_file(dir, "triaxial", {NAN, NAN, NAN, NAN}), 0.85), std::invalid_argument);

  std::ofstream(dir / "sweep.csv") << "scene_file,seed,fidelity,run_file,status,exit_code\n"
                                   << "a.toml,1,1," << a.string() << ",complete,0\n"
                                   << "b.toml,1,1," << b.string() << ",failed,1\n"
                                   << "c.toml,1,1,c.h5,pending,-1\n";
  const std::vector<std::filesystem::path> files = catalogue_run_files(dir / "sweep.csv");
  ASSERT_EQ(files.size(), 1u);
  EXPECT_EQ(files[0], a);
  std::ofstream(dir / "none.csv") << "scene_file,seed,fidelity,run_file,status\nb.toml,1,1,b.h5,failed\n";
  EXPECT_THROW(catalogue_run_files(dir / "none.csv"), std::invalid_argument);   // nothing complete
  std::ofstream(dir / "other.csv") << "t [s],mass_loss_ratio [-]\n0,0\n";
  EXPECT_THROW(catalogue_run_files(dir / "other.csv"), std::invalid_argument);  // not a catalogue
  EXPECT_THROW(catalogue_run_files(dir / "missing.csv"), std::invalid_argument);
}

}  // namespace
}  // namespace suffusion::training
