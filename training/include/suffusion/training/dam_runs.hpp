// The fem_ref dam runs a dam model is fitted to and measured against: each run of a dam sweep
// paired with its twin without erosion (the same scene with erosion.rate_coefficient = 0), their
// series resampled at whole days.
#pragma once

#include <map>
#include <string>
#include <vector>

#include "suffusion/fem/fem_scene.hpp"

namespace suffusion::training {

struct DamRun {
  std::string name;   // the scene's
  std::string shape;  // of its head history: the name's last part (steady, rising, seasonal)
  FemScene scene;
  std::vector<double> t_s;                              // 0, 1 d, 2 d, ... to the duration
  std::map<std::string, std::vector<double>> series;    // every series of the run file, at t_s
  double wall_s = 0.0;                                  // fem_ref's, for the speed chart
  const std::vector<double>& at(const std::string& series_name) const;  // throws naming it
};

struct DamRunPair {
  DamRun eroding, consolidating;  // with erosion, and its twin without
};

// The complete runs NAME.h5 with their twins NAME-off.h5 in `folder`; a run without a complete
// twin is skipped and named in `skipped`. BadInput when none pairs.
std::vector<DamRunPair> read_dam_runs(const std::string& folder, std::vector<std::string>& skipped);

// Linear interpolation of (t, y) at `at` (held outside).
std::vector<double> resample(const std::vector<double>& t, const std::vector<double>& y, const std::vector<double>& at);

}  // namespace suffusion::training
