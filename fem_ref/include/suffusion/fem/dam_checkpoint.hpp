// The restart state of a dam run (dam_run.hpp) and its checkpoint (suffusion/common/checkpoint.hpp):
// one list of fields with their dataset names drives both the save and the restore.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <vector>

#include "suffusion/common/checkpoint.hpp"

namespace suffusion::fem {

struct DamRunState {
  Eigen::VectorXd unknowns;            // ErosionModel::unknowns()
  Eigen::VectorXd reference;           // the unknowns after the undrained start
  double discharged_m2 = 0.0;          // fines discharged so far
  double dt_s = 0.0;                   // the step to take next
  std::vector<double> point_history;   // ErosionModel::point_history()
  std::int64_t failed_points = 0;      // ErosionModel::failed_points()
};

// The checkpoint of a state at a step and time.
Checkpoint dam_checkpoint(const DamRunState& state, std::int64_t step, double time_s);
// The state of a checkpoint; throws std::invalid_argument naming a missing field or one of
// the wrong size.
DamRunState dam_run_state(const Checkpoint& checkpoint);

}  // namespace suffusion::fem
