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
  return check;
}

EquilibriumCheck run_to_equilibrium(DemSystem& system, const StageTarget& target, const EquilibriumCriteria& criteria,
                                    const std::function<void(const EquilibriumCheck&)>& observe,
                                    double stage_start_s) {
  CuboidSample sample(system.walls());
  sample.servo(target.stress_Pa, target.servoed, target.servo_max_speed_m_s);
  sample.update_servos(system.time_step_s());
  const double start_s = stage_start_s >= 0.0 ? stage_start_s : system.time_s();
  while (true) {
    for (long s = 0; s < criteria.check_interval; ++s) {
      system.step();
      sample.update_servos(system.time_step_s());
    }
    const double stage_time_s = system.time_s() - start_s;
    const EquilibriumCheck check = check_equilibrium(system, target, criteria, stage_time_s);
    if (observe) observe(check);
    if (check.met() || stage_time_s >= criteria.max_time_s) return check;
  }
}

}  // namespace suffusion::dem
