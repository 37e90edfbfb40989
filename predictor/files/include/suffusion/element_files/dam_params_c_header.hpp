// A dam parameter set as a C header (`suffusion export PARAMS.toml --c-header`), for programs
// that embed the dam model without reading TOML: static const suffusion_dam_params and
// suffusion_dam_settings initialisers named after the set, every field by its designator
// (.cells[2].area_m2 = ...), so that the header stays right if suffusion/dam.h reorders its
// fields, and every double to 17 significant digits, the file's own bits.
#pragma once

#include <string>

#include "suffusion/element_files/dam_params_file.hpp"

namespace suffusion {

// The C identifier of a set's name: suffusion_dam_params_<name> with '.' and '-' as '_'.
std::string dam_params_c_name(const std::string& set_name);

// The header's text: suffusion_dam_params_<name>, suffusion_dam_settings_<name> and, when the
// set has points, suffusion_dam_point_names_<name>[] (the points' names in their order).
std::string dam_params_c_header(const DamParamsFile& file);

}  // namespace suffusion
