// Validation of parameter sets at setup: the first problem found, naming the parameter, the
// value given and what is accepted. No allocation, no exceptions (usable behind the C ABI).
#pragma once

#include <cstddef>
#include <optional>

namespace suffusion {

struct ParameterProblem {
  const char* parameter;  // e.g. "thesis_erosion.rate_coefficient"
  double value;
  const char* accepted;   // e.g. "> 0"
};

using ParameterCheck = std::optional<ParameterProblem>;

ParameterCheck require_finite(const char* parameter, double value);
ParameterCheck require_positive(const char* parameter, double value);      // > 0, finite
ParameterCheck require_non_negative(const char* parameter, double value);  // >= 0, finite
// 0 <= value < 1: contents and residual fractions
ParameterCheck require_fraction_below_one(const char* parameter, double value);

// "parameter thesis_erosion.rate_coefficient = -1: accepted > 0" into buffer (always
// terminated); returns the length the full message needs, as snprintf does.
int format_problem(const ParameterProblem& problem, char* buffer, std::size_t size);

}  // namespace suffusion
