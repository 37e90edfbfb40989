#include "suffusion/dem/sample_preparation.hpp"

#include <cstdio>
#include <numbers>
#include <stdexcept>

#include "suffusion/dem/cuboid_sample.hpp"

namespace suffusion::dem {

namespace {

std::string why_not(const EquilibriumCheck& c, const EquilibriumCriteria& criteria) {
  char text[480];
  const int n = std::snprintf(text, sizeof text,
                              "stresses (x, y, z) = (%.4g, %.4g, %.4g) kPa %s; unbalanced-force ratio %.3g (accepted <= "
                              "%.3g); kinetic energy ratio %.3g (accepted <= %.3g)",
                              c.stress_Pa.x() / 1e3, c.stress_Pa.y() / 1e3, c.stress_Pa.z() / 1e3,
                              c.stress_on_target ? "on target" : "off target", c.unbalanced_force_ratio,
                              criteria.unbalanced_force_ratio, c.kinetic_energy_ratio, criteria.kinetic_energy_ratio);
  if (criteria.settling_window_s > 0.0 && n > 0 && static_cast<std::size_t>(n) < sizeof text) {
    std::snprintf(text + n, sizeof text - static_cast<std::size_t>(n),
                  "; coordination number %.4g, changed by %.3g %% over the last %.3g s (accepted <= %.3g %%)",
                  c.coordination, 100.0 * c.settling.relative_change, criteria.settling_window_s,
                  100.0 * criteria.settling_tolerance);
  }
  return text;
}

double consolidation_stress_Pa(const PreparationSettings& s) { return s.isotropic_stress_Pa.value_or(s.radial_stress_Pa); }

StageTarget target_of(PreparationStage stage, const PreparationSettings& s) {
  StageTarget target;
  target.servo_max_speed_m_s = s.servo_max_speed_m_s;
  if (stage == PreparationStage::precompression) {
    target.stress_Pa = {0.0, 0.0, s.precompression_stress_Pa};
    target.servoed = {false, false, true};
  } else if (stage == PreparationStage::consolidation) {
    target.stress_Pa.setConstant(consolidation_stress_Pa(s));
    target.servoed.setConstant(true);
  } else {
    target.stress_Pa = {s.radial_stress_Pa, s.radial_stress_Pa, s.axial_stress_Pa};
    target.servoed.setConstant(true);
  }
  return target;
}

}  // namespace

const char* stage_name(PreparationStage stage) {
  switch (stage) {
    case PreparationStage::precompression: return "precompression";
    case PreparationStage::consolidation: return "consolidation";
    case PreparationStage::loading: return "loading";
    case PreparationStage::gravity_balance: return "gravity balance";
  }
  return "?";
}

std::vector<PreparationStage> preparation_stages(const PreparationSettings& settings) {
  std::vector<PreparationStage> stages{PreparationStage::precompression, PreparationStage::consolidation};
  const double isotropic = consolidation_stress_Pa(settings);
  if (settings.radial_stress_Pa != isotropic || settings.axial_stress_Pa != isotropic) {
    stages.push_back(PreparationStage::loading);
  }
  if (settings.gravity_m_s2 > 0.0) stages.push_back(PreparationStage::gravity_balance);
  return stages;
}

std::vector<StageEnd> prepare_sample(DemSystem& system, const PreparationSettings& settings, PreparationStage first,
                                     const std::function<void(PreparationStage, const EquilibriumCheck&)>& observe,
                                     double first_stage_start_s, const Settling& first_stage_settling) {
  std::vector<StageEnd> ends;
  for (const PreparationStage stage : preparation_stages(settings)) {
    if (stage < first) continue;
    if (settings.grain_friction) system.set_sphere_friction(*settings.grain_friction);
    system.set_gravity(stage == PreparationStage::gravity_balance ? Eigen::Vector3d(0.0, 0.0, -settings.gravity_m_s2)
                                                                  : Eigen::Vector3d::Zero());
    EquilibriumCriteria criteria = settings.criteria;
    if (stage == PreparationStage::gravity_balance) {
      criteria.min_time_s = settings.gravity_balance_min_time_s;
      criteria.settling_window_s = settings.gravity_balance_settling_window_s;
    }
    const EquilibriumCheck end = run_to_equilibrium(
        system, target_of(stage, settings), criteria,
        [&](const EquilibriumCheck& check) {
          if (observe) observe(stage, check);
        },
        ends.empty() ? first_stage_start_s : -1.0, ends.empty() ? first_stage_settling : Settling{});
    if (!end.met()) {
      throw std::runtime_error(std::string("sample preparation: the ") + stage_name(stage) +
                               " stage did not reach equilibrium within " +
                               std::to_string(settings.criteria.max_time_s) + " s: " + why_not(end, criteria));
    }
    ends.push_back({stage, end, system.time_s()});
  }
  return ends;
}

double cuboid_void_ratio(const DemSystem& system) {
  using std::numbers::pi;
  double solids = 0.0;
  for (const double r : system.particles().radius_m) solids += 4.0 / 3.0 * pi * r * r * r;
  return (cuboid_size_m(system.walls()).prod() - solids) / solids;
}

}  // namespace suffusion::dem
