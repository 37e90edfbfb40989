// Documentation of a scene schema, generated from the schema itself (configs/README.md holds
// the output for every kind; a test keeps the two identical).
#pragma once

#include <string>

#include "suffusion/common/config_schema.hpp"

namespace suffusion::config {

// "## Scene kind `element`", its description and a Markdown table with one row per key:
// key, type, unit, default (or "required" / "optional"), accepted values, meaning.
std::string markdown_key_table(const SceneSchema& schema);

}  // namespace suffusion::config
