#include "suffusion/predictor/parameter_check.hpp"

#include <cmath>
#include <cstdio>
#include <cstring>

namespace suffusion {

ParameterCheck require_finite(const char* parameter, double value) {
  if (std::isfinite(value)) return std::nullopt;
  return ParameterProblem{parameter, value, "a finite number"};
}

ParameterCheck require_in(const char* parameter, double value, AcceptedRange range, const char* unit) {
  if (range.contains(value)) return std::nullopt;
  return ParameterProblem{parameter, value, nullptr, nullptr, range, unit};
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

namespace {

// "> 0", "0 <= value < 1 rad", "a finite number" into text.
void describe(const AcceptedRange& r, const char* unit, char* text, std::size_t size) {
  const bool low = std::isfinite(r.min), high = std::isfinite(r.max);
  const char* below = r.min_inclusive ? "<=" : "<";
  const char* above = r.max_inclusive ? "<=" : "<";
  const bool units = unit != nullptr && std::strcmp(unit, "-") != 0;
  const char* space = units ? " " : "";
  if (!units) unit = "";
  if (low && high) {
    std::snprintf(text, size, "%.17g %s value %s %.17g%s%s", r.min, below, above, r.max, space, unit);
  } else if (low) {
    std::snprintf(text, size, "%s %.17g%s%s", r.min_inclusive ? ">=" : ">", r.min, space, unit);
  } else if (high) {
    std::snprintf(text, size, "%s %.17g%s%s", r.max_inclusive ? "<=" : "<", r.max, space, unit);
  } else {
    std::snprintf(text, size, "a finite number");
  }
}

}  // namespace

int format_problem(const ParameterProblem& problem, char* buffer, std::size_t size) {
  char range[96];
  const char* accepted = problem.accepted;
  if (accepted == nullptr) {
    describe(problem.range, problem.unit, range, sizeof range);
    accepted = range;
  }
  if (problem.key == nullptr) {
    return std::snprintf(buffer, size, "parameter %s = %.17g: accepted %s", problem.parameter, problem.value,
                         accepted);
  }
  return std::snprintf(buffer, size, "parameter %s = %.17g: accepted %s (file key %s)",
                       problem.parameter, problem.value, accepted, problem.key);
}

}  // namespace suffusion
