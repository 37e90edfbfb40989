// Writing parameter files (kind = "element_params", configs/README.md) from fitted sets: the
// tables in SI (time s, velocity m/s, mass loss a fraction), numbers to 17 digits, and the
// checksum and clock that provenance records.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "suffusion/element_files/element_params_file.hpp"
#include "suffusion/element_files/parameter_keys.hpp"

namespace suffusion::training {

using config::toml_number;
// "NAME (CHECKSUM), ...": the run files a set was fitted to, each named by its FNV-1a checksum.
std::string files_with_checksums(const std::vector<std::filesystem::path>& files);
std::string utc_now();  // ISO 8601
// Why the data leave a fitted parameter undetermined ("at its bound", "without a finite
// standard error"), or nullptr where they determine it.
const char* undetermined_because(bool at_bound, double standard_error);
// Why a fit may not be written ("train fit: ...; nothing written"), or nullptr where it may: not
// when it did not converge, nor when a parameter is at its bound or without a finite standard
// error (`determined` false) unless `accept_bounds`.
const char* why_not_written(bool converged, bool determined, bool accept_bounds);
// Writes `text` to `file` atomically (a killed write leaves the old file or none).
void write_params_file(const std::filesystem::path& file, const std::string& text);

}  // namespace suffusion::training
