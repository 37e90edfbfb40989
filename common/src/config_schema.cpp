#include "suffusion/common/config_schema.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>

#include "suffusion/common/format.hpp"

namespace suffusion::config {

bool Range::contains(double x) const {
  if (!std::isfinite(x)) return false;
  const bool above = min_inclusive ? x >= min : x > min;
  const bool below = max_inclusive ? x <= max : x < max;
  return above && below;
}

std::string Range::describe(const std::string& key, const std::string& unit) const {
  const bool has_min = std::isfinite(min);
  const bool has_max = std::isfinite(max);
  const std::string suffix = unit == "-" ? "" : " " + unit;
  if (!has_min && !has_max) return "any finite " + key;
  std::string text;
  if (has_min && has_max) {
    text = format_number(min) + (min_inclusive ? " <= " : " < ") + key +
           (max_inclusive ? " <= " : " < ") + format_number(max);
  } else if (has_min) {
    text = key + (min_inclusive ? " >= " : " > ") + format_number(min);
  } else {
    text = key + (max_inclusive ? " <= " : " < ") + format_number(max);
  }
  return text + suffix;
}

const KeySpec* SceneSchema::find(const std::string& path) const {
  for (const KeySpec& key : keys) {
    if (key.path == path) return &key;
  }
  return nullptr;
}

bool is_file_name(const std::string& name) {
  const auto allowed = [](char c) {
    return std::isalnum(static_cast<unsigned char>(c)) || c == '.' || c == '_' || c == '-';
  };
  return !name.empty() && name.size() <= 64 && name != "." && name != ".." &&
         std::all_of(name.begin(), name.end(), allowed);
}

std::string to_string(ValueKind kind) {
  switch (kind) {
    case ValueKind::real: return "real number";
    case ValueKind::integer: return "integer";
    case ValueKind::boolean: return "boolean";
    case ValueKind::text: return "string";
    case ValueKind::real_list: return "array of real numbers";
    case ValueKind::name: return "string";  // its characters are stated where they are refused
  }
  return "?";
}

}  // namespace suffusion::config
