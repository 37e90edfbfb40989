// The design of `report trends` (report_trends.hpp): the scaled scenes it runs, the trends that
// compare them, each trend's difference with its standard error, and the verdicts.
#pragma once

#include <functional>
#include <map>
#include <string>
#include <vector>

#include "suffusion/training/rve_runs.hpp"

namespace suffusion::training::trend_design {

struct Scene {
  const char* file;  // below configs/scenes/rve/, without .toml; the trends and the tables name it so
  const char* what;  // its place in the design
};

// Every scene a trend may need, in the tables' order.
const std::vector<Scene>& scenes();

using Runs = std::vector<std::vector<RveOutcome>>;  // [seed][start]
using Outcomes = std::map<std::string, Runs>;        // by scene
using BySeed = std::vector<std::vector<double>>;     // one measure of a scene's runs, [seed][start]

// One measure of a scene's runs.
BySeed per_seed(const Outcomes& o, const std::string& scene, double RveOutcome::*measure);
std::vector<double> every_run(const BySeed& v);

struct Difference {
  double value = 0.0, standard_error = 0.0;
  double start_scatter = 0.0;  // standard deviation of one run's difference over its starts; NaN for one start
};

struct Trend {
  const char* key;        // its name on the command line
  const char* statement;  // as the thesis finds it, with the difference's sign it implies
  const char* measure;
  std::vector<std::string> scenes;  // the runs it compares
  double RveOutcome::*quantity;     // what it compares of them
  // > 0 where the thesis' trend holds; given the quantity of each scene, in the order listed.
  std::function<Difference(const std::vector<BySeed>&)> difference;

  // NaN where a run has no value (a critical gradient the rule did not find).
  Difference of(const Outcomes& o) const;
};

// Every trend, in the report's order.
const std::vector<Trend>& trends();

// On one seed the starts alone would give an error: no verdict, the samples' scatter is unknown.
const char* verdict(const Difference& d, int seeds);

// The trends named by `keys` (all when empty), in the list's order.
std::vector<const Trend*> selected_trends(const std::vector<std::string>& keys);
// Whether a chosen trend compares `scene`.
bool needed(const std::vector<const Trend*>& chosen, const std::string& scene);

}  // namespace suffusion::training::trend_design
