// Erosion cases from suffusion run files (`suffusion dem` with test.type = "suffusion"): the
// rows of the test (phase 4), time from its start, the mass-loss ratio, and the conditions the
// law responds to as means over the test: v_f the superficial (Darcy) velocity, p' and
// eta = max(q / p', 0) from the walls' stresses. The law holds its conditions constant, so only runs at
// a constant gradient (the Table 6.2 scenes) are accepted.
#pragma once

#include <cstdint>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "suffusion/common/run_file.hpp"
#include "suffusion/training/erosion_fit.hpp"

namespace suffusion::training {

// Opens a run file written by dem_ref. Throws std::invalid_argument naming the file when it
// cannot be read, or when another solver wrote it: "...; " + `needed` (what the caller fits,
// e.g. "the erosion fit needs dem_ref suffusion runs").
std::unique_ptr<RunReader> open_dem_run(const std::filesystem::path& run_file, const std::string& needed);
// The run's summary value `name`; NaN when it has none.
double summary_value(const RunReader& run, const std::string& name);

// Throws std::invalid_argument naming the file: not a dem_ref run file, no suffusion test, a
// gradient that changes, fewer than 3 rows.
ErosionCase erosion_case_from_run(const std::filesystem::path& run_file, double peak_stress_ratio);

// A case with where it came from: what a parameter file records and a catalogue is checked by.
struct RunCase {
  ErosionCase erosion;
  std::filesystem::path file;
  std::int64_t schema_version = 0;
  std::string solver_version;
  std::int64_t fidelity = 0;  // the run's sample fidelity (dem --fidelity)
  std::int64_t seed = 0;
  double wall_s = 0.0;        // the run's own wall time
};
RunCase run_case_from_file(const std::filesystem::path& run_file, double peak_stress_ratio);

// Throws std::invalid_argument when the runs cannot be fitted together: none, incomplete ones,
// or runs of different schema versions, solver versions or fidelities (each named).
void check_runs_fit_together(const std::vector<RunCase>& runs);

// The run files of a catalogue written by `suffusion train sweep` (CSV): its complete rows, in
// order. Throws std::invalid_argument for a file that is not such a catalogue or has no complete
// run.
std::vector<std::filesystem::path> catalogue_run_files(const std::filesystem::path& catalogue);

// The run files that `inputs` name: a catalogue's (.csv) complete runs, found as the catalogue
// writes them or else beside it, or run files themselves. Throws as catalogue_run_files does.
std::vector<std::filesystem::path> run_files_of(const std::vector<std::string>& inputs);

// The erosion cases of run_files_of(inputs), checked to fit together. Throws
// std::invalid_argument as the functions above do.
std::vector<RunCase> runs_of(const std::vector<std::string>& inputs, double peak_stress_ratio);

}  // namespace suffusion::training
