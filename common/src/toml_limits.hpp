// Limits a scene file's text is held to before the TOML parser reads it. The parser recurses
// once per component of a dotted key or table header and once per nested array or inline
// table, so a file nested tens of thousands deep would overflow the stack; a scan of the text
// (strings and comments skipped) refuses it first, naming where.
#pragma once

#include <cstddef>
#include <optional>
#include <string>
#include <string_view>

#include "suffusion/common/config.hpp"

namespace suffusion::config {

inline constexpr std::size_t max_scene_bytes = std::size_t{1} << 20;  // 1 MiB
inline constexpr int max_key_components = 16;  // of a dotted key or a table header
inline constexpr int max_value_nesting = 16;   // arrays and inline tables within each other

struct LimitExceeded {
  SourcePosition where;
  std::string message;
};

// The first limit `text` exceeds; nullopt when it keeps them all.
std::optional<LimitExceeded> exceeded_toml_limit(std::string_view text);

}  // namespace suffusion::config
