// Writing parameter files (kind = "element_params", configs/README.md) from fitted sets: the
// tables in SI (time s, velocity m/s, mass loss a fraction), numbers to 17 digits, and the
// checksum and clock that provenance records.
#pragma once

#include <cstdint>
#include <filesystem>
#include <string>

#include "suffusion/predictor/critical_state.hpp"
#include "suffusion/predictor/erosion_thesis.hpp"

namespace suffusion::cli {

std::string toml_number(double x);
std::string erosion_tables(const ThesisErosionParams& params);          // [units] and [erosion]
std::string critical_state_table(const CriticalStateParams& params);    // [critical_state]
// FNV-1a over the file's bytes: names the exact run files a parameter set came from.
std::uint64_t file_checksum(const std::filesystem::path& file);
std::string utc_now();  // ISO 8601
// Whether a fit may be written: not when it did not converge, nor when a parameter is at its
// bound or without a finite standard error (`determined` false) unless `accept_bounds`; says
// why on stderr when not.
bool may_write_fit(bool converged, bool determined, bool accept_bounds);
// Writes `text` to `file` atomically (a killed write leaves the old file or none).
void write_params_file(const std::filesystem::path& file, const std::string& text);

}  // namespace suffusion::cli
