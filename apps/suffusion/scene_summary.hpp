// Human-readable summary of a validated scene, in engineering units.
#pragma once

#include <iosfwd>

#include "suffusion/element_files/element_scene.hpp"

namespace suffusion::cli {

void print_summary(const ElementScene& scene, const std::string& file, std::ostream& out);

}  // namespace suffusion::cli
