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

// A problem the predictor's check found, in the terms of the file it came from: "key
// 'stress.deviatoric' = 0 kPa: accepted ..." in the key's unit where it has a fixed one (in SI
// otherwise); the C ABI's terms where the problem names no key.
std::string file_message(const ParameterProblem& problem);

// The largest value a file may give a key in kPa or MPa that the laws take without bound (1e5:
// 100 MPa of stress, 100 GPa of modulus): a value in Pa under such a key lands beyond it. The
// C ABI keeps the laws' own ranges.
inline constexpr double plausible_max_in_kPa_or_MPa = 1e5;

template <class Cpp, class C>
KeySpec key_spec(const Parameter<Cpp, C>& p) {
  const bool fixed = p.scale == FileScale::fixed;
  Range range{p.accepted.min, p.accepted.max, p.accepted.min_inclusive, p.accepted.max_inclusive};
  if ((std::strcmp(p.unit, "kPa") == 0 || std::strcmp(p.unit, "MPa") == 0) && range.max > plausible_max_in_kPa_or_MPa) {
    range.max = plausible_max_in_kPa_or_MPa;
    range.max_inclusive = true;
  }
  KeySpec key{p.key, ValueKind::real, p.unit, fixed ? p.to_si : 1.0, {}, p.required(), range, {},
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
