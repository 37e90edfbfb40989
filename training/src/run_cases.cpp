#include "suffusion/training/run_cases.hpp"

#include <algorithm>
#include <memory>
#include <cmath>
#include <stdexcept>

#include "suffusion/common/run_file.hpp"

namespace suffusion::training {

namespace {
constexpr double test_phase = 4.0;  // the run file's phase of the test (dem_run)
}

ErosionCase erosion_case_from_run(const std::filesystem::path& file, double peak_stress_ratio) {
  const std::string name = file.string();
  std::unique_ptr<RunReader> run;
  try {
    run = std::make_unique<RunReader>(file);
  } catch (const std::exception& error) {
    throw std::invalid_argument("train: " + name + ": " + error.what());
  }
  if (run->text_attribute("solver") != "dem_ref") {
    throw std::invalid_argument("train: " + name + " is a run file of " + run->text_attribute("solver") +
                                "; the erosion fit needs dem_ref suffusion runs");
  }
  const std::vector<double> phase = run->series("phase").values, time = run->series("t").values;
  const std::vector<double> loss = run->series("mass_loss_ratio").values,
                            velocity = run->series("superficial_velocity").values,
                            gradient = run->series("hydraulic_gradient").values,
                            p = run->series("mean_stress").values, q = run->series("deviatoric_stress").values;
  ErosionCase c;
  c.name = run->text_attribute("scene");
  double v_sum = 0.0, p_sum = 0.0, q_sum = 0.0, lowest = INFINITY, highest = -INFINITY, start = NAN;
  for (std::size_t r = 0; r < phase.size(); ++r) {
    if (phase[r] != test_phase || std::isnan(gradient[r])) continue;
    if (std::isnan(start)) start = time[r];
    c.time_s.push_back(time[r] - start);
    c.mass_loss.push_back(loss[r]);
    v_sum += velocity[r];
    p_sum += p[r];
    q_sum += q[r];
    lowest = std::min(lowest, gradient[r]);
    highest = std::max(highest, gradient[r]);
  }
  if (c.time_s.size() < 3) throw std::invalid_argument("train: " + name + " holds no suffusion test (fewer than 3 rows)");
  if (highest - lowest > 1e-9 * highest) {
    throw std::invalid_argument("train: " + name + ": the gradient runs from " + std::to_string(lowest) + " to " +
                                std::to_string(highest) +
                                "; the erosion law's fit needs runs at a constant gradient (erosion.schedule = \"constant\")");
  }
  const double rows = static_cast<double>(c.time_s.size());
  // The upward seepage force loads the top wall and unloads the bottom one, so the walls of an
  // isotropic sample read a slightly negative q: eta is taken as at least 0 (the law's domain).
  c.conditions = {v_sum / rows, p_sum / rows, std::max(0.0, q_sum / p_sum), peak_stress_ratio};
  return c;
}

}  // namespace suffusion::training
