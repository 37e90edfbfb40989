// Synthetic erosion cases: the thesis Table 6.2 design (i, p', eta; v_f = k_0 i with
// k_0 = 2.1e-3 m/s) run through predictor's law with known parameters, mass losses every 0.25 s
// over 8.5 s, plus Gaussian noise. For the calibration's recovery tests and its benchmark.
#pragma once

#include <random>
#include <string>
#include <vector>

#include "suffusion/predictor/thesis_cases.hpp"
#include "suffusion/training/erosion_fit.hpp"

namespace suffusion::testing {

inline std::vector<training::ErosionCase> synthetic_erosion_cases(const ThesisErosionParams& truth, double noise,
                                                                  unsigned seed) {
  std::mt19937_64 random(seed);
  std::normal_distribution<double> gauss(0.0, noise);
  std::vector<training::ErosionCase> cases;
  for (const ThesisCase& t : thesis_table_6_2_cases) {
    training::ErosionCase c;
    c.name = "case " + std::to_string(t.number);
    c.conditions = {2.1e-3 * t.gradient, t.mean_stress_Pa, t.stress_ratio, thesis_table_6_3_peak_stress_ratio};
    for (double time = 0.25; time <= 8.5 + 1e-9; time += 0.25) c.time_s.push_back(time);
    c.mass_loss = training::predicted_mass_loss(truth, c);
    for (double& m : c.mass_loss) m += gauss(random);
    cases.push_back(c);
  }
  return cases;
}

// A start for the fits far from `truth` in every fitted value (p_ref held).
inline ThesisErosionParams far_start(const ThesisErosionParams& truth) {
  ThesisErosionParams start = truth;
  start.max_final_loss = 0.5;
  start.stress_coefficient = 0.5;
  start.stress_ratio_coefficient = 1.5;
  start.stress_ratio_exponent = 2.0;
  start.onset_steepness_s_m = 100.0;
  start.critical_velocity_m_s = 0.02;
  start.rate_coefficient = 10.0;
  start.velocity_exponent = 1.5;
  start.stress_exponent = -1.0;
  return start;
}

}  // namespace suffusion::testing
