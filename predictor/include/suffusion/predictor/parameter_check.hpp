// Validation of parameter sets at setup: the first problem found, naming the parameter, the
// value given and what is accepted. No allocation, no exceptions (usable behind the C ABI).
#pragma once

#include <cstddef>
#include <limits>
#include <optional>

namespace suffusion {

// Bounds on a value; a value outside them, or not finite, is refused.
struct AcceptedRange {
  double min = -std::numeric_limits<double>::infinity();
  double max = std::numeric_limits<double>::infinity();
  bool min_inclusive = false;
  bool max_inclusive = false;

  // x - x is 0 only for finite x (NaN and inf give NaN); std::isfinite is not constexpr.
  constexpr bool contains(double x) const {
    return x - x == 0.0 && (min_inclusive ? x >= min : x > min) && (max_inclusive ? x <= max : x < max);
  }
};

struct ParameterProblem {
  const char* parameter;  // e.g. "erosion.rate_coefficient" (the C ABI field where there is one)
  double value;
  const char* accepted = nullptr;  // e.g. "> 0"; nullptr: `range` says it
  const char* key = nullptr;       // the file key, where there is one: "erosion.lambda_e"
  AcceptedRange range{};
  const char* unit = nullptr;      // of value and range; nullptr or "-": dimensionless
};

using ParameterCheck = std::optional<ParameterProblem>;

ParameterCheck require_finite(const char* parameter, double value);
// Within `range` (its unit, if any, for the message).
ParameterCheck require_in(const char* parameter, double value, AcceptedRange range, const char* unit = nullptr);
ParameterCheck require_positive(const char* parameter, double value);      // > 0, finite
ParameterCheck require_non_negative(const char* parameter, double value);  // >= 0, finite
// 0 <= value < 1: contents and residual fractions
ParameterCheck require_fraction_below_one(const char* parameter, double value);

// "parameter erosion.rate_coefficient = -1: accepted > 0 (file key erosion.lambda_e)"
// into buffer (always terminated); returns the length the full message needs, as snprintf does.
int format_problem(const ParameterProblem& problem, char* buffer, std::size_t size);

}  // namespace suffusion
