#include "suffusion/dem/equilibrium.hpp"

#include <cmath>

namespace suffusion::dem {

double unbalanced_force_ratio(const DemSystem& system) {
  const Particles& p = system.particles();
  const double contact = system.mean_contact_force_N();
  if (p.size() == 0 || contact == 0.0) return std::numeric_limits<double>::infinity();
  double net = 0.0;
  for (const Eigen::Vector3d& f : p.force_N) net += f.norm();
  return net / static_cast<double>(p.size()) / contact;
}

double mean_coordination(const DemSystem& system) {
  const std::size_t n = system.particles().size();
  return n == 0 ? 0.0 : 2.0 * static_cast<double>(system.contacts()) / static_cast<double>(n);
}

EquilibriumCheck check_equilibrium(const DemSystem& system, const StageTarget& target,
                                   const EquilibriumCriteria& criteria, double stage_time_s) {
  EquilibriumCheck check;
  check.stage_time_s = stage_time_s;
  check.long_enough = stage_time_s >= criteria.min_time_s;
  check.stress_Pa = cuboid_stress_Pa(system.walls());
  check.stress_on_target = true;
  for (int a = 0; a < 3; ++a) {
    if (target.servoed[a]) {
      const double error = std::fabs(check.stress_Pa[a] - target.stress_Pa[a]);
      check.stress_on_target = check.stress_on_target && error <= criteria.stress_tolerance * target.stress_Pa[a];
    }
  }
  check.unbalanced_force_ratio = unbalanced_force_ratio(system);
  const Particles& p = system.particles();
  double translation_J = 0.0;
  for (std::size_t i = 0; i < p.size(); ++i) translation_J += 0.5 * p.mass_kg[i] * p.velocity_m_s[i].squaredNorm();
  const double elastic_J = system.energy().elastic_J;
  check.kinetic_energy_ratio = elastic_J > 0.0 ? translation_J / elastic_J : std::numeric_limits<double>::infinity();
  check.at_rest = check.unbalanced_force_ratio <= criteria.unbalanced_force_ratio &&
                  check.kinetic_energy_ratio <= criteria.kinetic_energy_ratio;
  check.coordination = mean_coordination(system);
  return check;
}

EquilibriumCheck run_to_equilibrium(DemSystem& system, const StageTarget& target, const EquilibriumCriteria& criteria,
                                    const std::function<void(const EquilibriumCheck&)>& observe,
                                    double stage_start_s, Settling settling) {
  CuboidSample sample(system.walls());
  sample.servo(target.stress_Pa, target.servoed, target.servo_max_speed_m_s);
  sample.update_servos(system.time_step_s());
  const double start_s = stage_start_s >= 0.0 ? stage_start_s : system.time_s();
  if (std::isnan(settling.coordination)) settling = {system.time_s() - start_s, mean_coordination(system), NAN};
  const bool judge_settling = criteria.settling_window_s > 0.0;
  while (true) {
    for (long s = 0; s < criteria.check_interval; ++s) {
      system.step();
      sample.update_servos(system.time_step_s());
    }
    const double stage_time_s = system.time_s() - start_s;
    EquilibriumCheck check = check_equilibrium(system, target, criteria, stage_time_s);
    // The relative slack keeps a window of a whole number of checks from sliding by one.
    if (judge_settling && stage_time_s - settling.sampled_at_s >= criteria.settling_window_s * (1.0 - 1e-9)) {
      const double change = std::fabs(check.coordination - settling.coordination);
      settling = {stage_time_s, check.coordination, change == 0.0 ? 0.0 : change / check.coordination};
    }
    check.settling = settling;
    check.settled = !judge_settling || settling.relative_change <= criteria.settling_tolerance;
    if (observe) observe(check);
    if (check.met() || stage_time_s >= criteria.max_time_s) return check;
  }
}

}  // namespace suffusion::dem
