#include "suffusion/element_files/parameter_keys.hpp"

#include <cstdio>

namespace suffusion::config {

std::string toml_number(double x) {
  char text[32];
  std::snprintf(text, sizeof text, "%.17g", x);
  return text;
}

}  // namespace suffusion::config
