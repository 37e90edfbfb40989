// Every parameter of a law declared once: its file key, its C++ member and C ABI
// field, its units, default, accepted range, calibration bounds, one line of doc and its thesis
// equation. The tables of each law (parameter_tables.hpp) drive the C struct <-> C++
// conversions and the checks of the C ABI, the parameter-file schema, reader and writer in
// common/, `suffusion keys` and configs/README.md, and the fits' parameter bounds in training/.
//
// Units: members and C fields hold SI. A parameter file holds `file value * to_si = SI`; where
// the unit is one of the file's [units] choices (the erosion law's time, velocity and mass-loss
// units) the factor depends on them (FileScale), and the writer writes SI.
#pragma once

#include <cmath>
#include <cstddef>
#include <limits>

#include "suffusion/predictor/parameter_check.hpp"

namespace suffusion {

// How a file value converts to SI.
enum class FileScale {
  fixed,         // by the entry's to_si
  erosion_rate,  // [time]^-1 [velocity]^-a_e of the file's [units] (lambda_e)
  per_velocity,  // [velocity]^-1
  velocity,      // [velocity]
  mass_loss,     // [mass_loss]
};

// The factors of a parameter file's [units] choices (SI: all 1).
struct FileUnits {
  double time_s = 1.0;
  double velocity_m_s = 1.0;
  double mass_loss = 1.0;
};

// Bounds a calibration searches within, in the unit the parameter file is written in (SI where
// the scale is one of the file's [units]); `logarithmic`: searched by its logarithm.
struct FitBounds {
  double lower = 0.0, upper = 0.0;
  bool logarithmic = false;
};

template <class Cpp, class C>
struct Parameter {
  const char* key;      // dotted file key: "erosion.lambda_e"
  const char* c_field;  // the C ABI field, for messages: "erosion.rate_coefficient"
  double Cpp::*member;
  double C::*c_member;
  const char* unit;     // of the file value: "kPa", "[velocity]^-1", "-"
  const char* si_unit;  // of the member: "Pa", "s/m", "-"
  FileScale scale;
  double to_si;         // FileScale::fixed: SI = file value * to_si
  double default_si;    // NaN: required in a parameter file
  AcceptedRange accepted;  // in the file's unit; only 0 and infinite bounds where scale != fixed
  FitBounds fit;        // lower == upper: not calibrated
  const char* doc;
  const char* equation;  // "thesis Eq 6.1"

  bool required() const { return std::isnan(default_si); }
  bool calibrated() const { return fit.lower < fit.upper; }
};

inline constexpr double required_parameter = std::numeric_limits<double>::quiet_NaN();

// The accepted range in SI (the file's range times its fixed factor; scale-free otherwise).
template <class Cpp, class C>
constexpr AcceptedRange accepted_si(const Parameter<Cpp, C>& p) {
  const double f = p.scale == FileScale::fixed ? p.to_si : 1.0;
  return {p.accepted.min * f, p.accepted.max * f, p.accepted.min_inclusive, p.accepted.max_inclusive};
}

// The first member outside its accepted range, naming its C field and its file key.
template <class Cpp, class C, std::size_t N>
ParameterCheck check_against(const Parameter<Cpp, C> (&table)[N], const Cpp& params) {
  for (const Parameter<Cpp, C>& p : table) {
    const double value = params.*p.member;
    const AcceptedRange range = accepted_si(p);
    if (!range.contains(value)) return ParameterProblem{p.c_field, value, nullptr, p.key, range, p.si_unit};
  }
  return std::nullopt;
}

template <class Cpp, class C, std::size_t N>
void copy_to_cpp(const Parameter<Cpp, C> (&table)[N], const C& from, Cpp& to) {
  for (const Parameter<Cpp, C>& p : table) to.*p.member = from.*p.c_member;
}

template <class Cpp, class C, std::size_t N>
void copy_to_c(const Parameter<Cpp, C> (&table)[N], const Cpp& from, C& to) {
  for (const Parameter<Cpp, C>& p : table) to.*p.c_member = from.*p.member;
}

// The members that have defaults set to them (required ones are left as they are).
template <class Cpp, class C, std::size_t N>
void set_defaults(const Parameter<Cpp, C> (&table)[N], Cpp& params) {
  for (const Parameter<Cpp, C>& p : table) {
    if (!p.required()) params.*p.member = p.default_si;
  }
}

}  // namespace suffusion
