// The options the ensemble reports (`report rve`, `report trends`, `report fidelity`) share.
#pragma once

#include <string>

#include <CLI/CLI.hpp>

#include "suffusion/training/rve_runs.hpp"

namespace suffusion::cli {

// --seeds, --fidelity, --processes, --out-dir (the help naming `run_dir`) and --resume.
void add_ensemble_options(CLI::App& command, training::EnsembleOptions& options, const std::string& run_dir);
// The --resume flag of a report that runs through training::run_rves.
void add_resume_flag(CLI::App& command, bool& resume);

}  // namespace suffusion::cli
