#include "suffusion/predictor/parameter_check.hpp"

#include <cmath>
#include <cstdio>

namespace suffusion {

ParameterCheck require_finite(const char* parameter, double value) {
  if (std::isfinite(value)) return std::nullopt;
  return ParameterProblem{parameter, value, "a finite number"};
}

ParameterCheck require_positive(const char* parameter, double value) {
  if (std::isfinite(value) && value > 0.0) return std::nullopt;
  return ParameterProblem{parameter, value, "> 0"};
}

ParameterCheck require_non_negative(const char* parameter, double value) {
  if (std::isfinite(value) && value >= 0.0) return std::nullopt;
  return ParameterProblem{parameter, value, ">= 0"};
}

ParameterCheck require_fraction_below_one(const char* parameter, double value) {
  if (std::isfinite(value) && value >= 0.0 && value < 1.0) return std::nullopt;
  return ParameterProblem{parameter, value, "0 <= value < 1"};
}

int format_problem(const ParameterProblem& problem, char* buffer, std::size_t size) {
  return std::snprintf(buffer, size, "parameter %s = %.17g: accepted %s", problem.parameter,
                       problem.value, problem.accepted);
}

}  // namespace suffusion
