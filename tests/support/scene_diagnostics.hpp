// What the config engine says of a scene text: its diagnostics, none when it validates.
#pragma once

#include <string>
#include <vector>

#include "suffusion/common/config.hpp"

namespace suffusion::testing {

inline std::vector<config::Diagnostic> diagnostics_of(const std::string& text, const config::SchemaRegistry& kinds) {
  try {
    config::parse_scene(text, "scene.toml", kinds);
  } catch (const config::ConfigError& error) {
    return error.diagnostics();
  }
  return {};
}

}  // namespace suffusion::testing
