// The end of a quasi-static stage (thesis §3.2.2: compression, servo to the target stresses,
// gravity balance): the servoed stresses on target and the sample at rest, judged by
//   unbalanced-force ratio  UFR = mean_i |F_i| / mean_c |f_c|   (net force on each sphere,
//                                 gravity included, over the mean sphere-sphere contact force)
//   kinetic energy ratio    KE / E_el                             (translation over the elastic
//                                 energy stored in the contacts; rotation is left out: a
//                                 grain touching only smooth walls keeps its spin for ever
//                                 without bearing on the sample)
//   settling                the coordination number Z = 2C/N (C touching sphere pairs, N
//                                 spheres), sampled at the first check after each settling
//                                 window of stage time, changed by at most the tolerance x Z
//                                 over the last window (judged only where a window is set: the
//                                 gravity balance). Grains without contacts (fines loose in the
//                                 coarse pores) pass both ratios while they still fall and roll
//                                 into place: their weight and kinetic energy are small beside
//                                 the skeleton's contact forces and elastic energy.
// checked every `check_interval` steps; the stage ends at the first check that meets all of
// them once it has lasted its minimum time.
#pragma once

#include <Eigen/Core>
#include <cmath>
#include <functional>

#include "suffusion/dem/cuboid_sample.hpp"
#include "suffusion/dem/system.hpp"

namespace suffusion::dem {

struct EquilibriumCriteria {
  double stress_tolerance = 0.02;          // |sigma - target| <= this * target, servoed axes
  double unbalanced_force_ratio = 0.01;
  double kinetic_energy_ratio = 1e-3;
  double min_time_s = 0.0;                 // stage time before which it does not end
  double max_time_s = 1.0;                 // stage time after which it has failed
  long check_interval = 200;               // steps
  double settling_window_s = 0.0;          // 0: settling not judged
  double settling_tolerance = 0.01;        // |Z - Z one window earlier| <= this * Z
};

// Where the settling stands: the last sample of Z. Carried over a checkpoint, so that a stage
// resumed at one of its checks ends where an uninterrupted one does.
struct Settling {
  double sampled_at_s = 0.0;     // stage time of the last sample
  double coordination = NAN;     // Z then; NaN: none yet (the stage samples at its start)
  double relative_change = NAN;  // |Z - Z one window before| / Z there; NaN: no full window yet
};

// What a check saw.
struct EquilibriumCheck {
  double stage_time_s = 0.0;
  Eigen::Vector3d stress_Pa = Eigen::Vector3d::Zero();
  double unbalanced_force_ratio = 0.0;
  double kinetic_energy_ratio = 0.0;
  bool stress_on_target = false;   // every servoed axis within the tolerance
  bool at_rest = false;            // both ratios below theirs
  bool long_enough = false;        // the stage has lasted its minimum time
  double coordination = 0.0;       // Z now
  Settling settling;
  bool settled = true;             // the settling within its tolerance, or not judged
  bool met() const { return stress_on_target && at_rest && long_enough && settled; }  // the stage ends
};

double unbalanced_force_ratio(const DemSystem& system);

// Z = 2C/N from the last step's count of touching sphere pairs (cheap: no contact list).
double mean_coordination(const DemSystem& system);

// The walls of the axes `servoed` follow a stress servo (CuboidSample::servo); the others
// stand still.
struct StageTarget {
  Eigen::Vector3d stress_Pa = Eigen::Vector3d::Zero();
  Eigen::Matrix<bool, 3, 1> servoed = Eigen::Matrix<bool, 3, 1>::Constant(false);
  double servo_max_speed_m_s = 0.1;
};

// Runs the system, its first six walls the faces of a cuboid servoed to `target`, until
// equilibrium or max_time_s (of stage time, from stage_start_s; < 0: now). `observe` is called at every check (for output and
// checkpoints). Returns the last check; its `met()` tells whether the stage converged.
// A stage resumed from a checkpoint taken at one of its checks passes the time it started at
// and the settling of that check.
EquilibriumCheck run_to_equilibrium(DemSystem& system, const StageTarget& target, const EquilibriumCriteria& criteria,
                                    const std::function<void(const EquilibriumCheck&)>& observe = {},
                                    double stage_start_s = -1.0, Settling settling = {});

// One check of the current state against the criteria; the settling is not judged (a single
// state cannot tell it).
EquilibriumCheck check_equilibrium(const DemSystem& system, const StageTarget& target,
                                   const EquilibriumCriteria& criteria, double stage_time_s);

}  // namespace suffusion::dem
