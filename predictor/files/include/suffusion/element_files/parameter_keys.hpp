// Parameter tables (suffusion/predictor/parameter_table.hpp) as file keys: the
// schema entry of each parameter, and the TOML lines that write a set back. Reading a written
// set gives the same bits: a value read as v * to_si is written as (v * to_si) / to_si, which
// multiplies back to the same double (tests/common checks it for every fixed factor).
#pragma once

#include <cstring>
#include <string>

#include "suffusion/common/config_schema.hpp"
#include "suffusion/predictor/parameter_table.hpp"

namespace suffusion::config {

// x to 17 significant digits, which read back to the same double.
std::string toml_number(double x);

template <class Cpp, class C>
KeySpec key_spec(const Parameter<Cpp, C>& p) {
  const bool fixed = p.scale == FileScale::fixed;
  KeySpec key{p.key, ValueKind::real, p.unit, fixed ? p.to_si : 1.0, {}, p.required(),
              Range{p.accepted.min, p.accepted.max, p.accepted.min_inclusive, p.accepted.max_inclusive}, {},
              std::string(p.doc) + ", " + p.equation + " (C ABI: suffusion_params." + p.c_field + ")"};
  if (!p.required()) key.fallback = p.default_si / p.to_si;
  return key;
}

// "name = value  # unit" for each parameter of `table` (its key after the table's name),
// fixed-scale values in the file's unit, the others in SI.
template <class Cpp, class C, std::size_t N>
std::string toml_lines(const Parameter<Cpp, C> (&table)[N], const Cpp& values) {
  std::string text;
  for (const Parameter<Cpp, C>& p : table) {
    const bool fixed = p.scale == FileScale::fixed;
    const char* unit = fixed ? p.unit : p.si_unit;
    const double si = values.*p.member;
    text += std::string(std::strchr(p.key, '.') + 1) + " = " + toml_number(fixed ? si / p.to_si : si);
    if (std::strcmp(unit, "-") != 0) text += std::string("  # ") + unit;
    text += '\n';
  }
  return text;
}

}  // namespace suffusion::config
