// Parameter files of the dam reduced-order model (kind = "dam_params", written by `suffusion
// train fit-dam`, read by `suffusion predict` on dam scenes and `suffusion export --c-header`):
// the soil, the cells and watched points with their trained factors, the calibrated head range,
// the provenance and the fit's figures. Values in SI (the critical state in its table's units),
// every double with 17 significant digits: a file read back gives the same bits.
#pragma once

#include <string>
#include <utility>
#include <vector>

#include "suffusion/common/config.hpp"
#include "suffusion/predictor/dam_model.hpp"

namespace suffusion {

struct DamParamsFile {
  std::string name;
  DamModelParams model;
  DamSettings settings;                  // its calibrated head range and largest sub-step
  std::vector<std::string> point_names;  // model.point_count names (crest, slope_toe, ...)
  std::string training_runs, held_out_runs;  // provenance: the runs' names, comma separated
  std::string sweep, git_describe, created_utc;
  std::vector<std::pair<std::string, double>> quality;  // fit figures, e.g. {"rms_settlement_crest_m", 1e-4}
};

namespace config {
const SceneSchema& dam_params_schema();
}

// The file's text. Names (the set's, the points', the quality figures') must be what the schema
// accepts; std::invalid_argument naming the one that is not.
std::string dam_params_toml(const DamParamsFile& file);
// Writes dam_params_toml(file) to `path` atomically (a killed write leaves the old file or none).
void write_dam_params_file(const std::string& path, const DamParamsFile& file);

// Reads and validates `path`: config::ConfigError (exit code 2) with each problem at its line,
// the model's too (check(DamModelParams), check(DamSettings), named by the file key:
// "key 'cells.area[2]' = -1 m^2: accepted ..."); a file of another kind is refused naming its
// kind, with "dam_params" accepted.
DamParamsFile read_dam_params_file(const std::string& path);
// The set of a table validated against dam_params_schema().
DamParamsFile make_dam_params(const config::SceneTable& table);

}  // namespace suffusion
