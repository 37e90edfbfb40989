#include "suffusion/element_files/parameter_keys.hpp"

#include <cstdio>
#include <optional>

#include "suffusion/common/format.hpp"
#include "suffusion/predictor/parameter_tables.hpp"

namespace suffusion::config {

namespace {

struct FileTerms {
  const char* unit;  // of the value and range below
  double to_si;
  AcceptedRange range;
};

// The unit and range of `key` in its file, where its unit is fixed.
template <class Cpp, class C, std::size_t N>
std::optional<FileTerms> fixed_terms(const Parameter<Cpp, C> (&table)[N], const char* key) {
  const Parameter<Cpp, C>* p = find_parameter(table, key);
  if (p == nullptr || p->scale != FileScale::fixed) return std::nullopt;
  return FileTerms{p->unit, p->to_si, p->accepted};
}

// As the keys table writes ranges: "0 < x < 2.97", "x > 0 kPa".
std::string describe(const AcceptedRange& r, const std::string& unit) {
  return Range{r.min, r.max, r.min_inclusive, r.max_inclusive}.describe("x", unit);
}

}  // namespace

std::string toml_number(double x) {
  char text[32];
  std::snprintf(text, sizeof text, "%.17g", x);
  return text;
}

std::string file_message(const ParameterProblem& problem) {
  if (problem.key == nullptr) {
    char message[256];
    format_problem(problem, message, sizeof message);
    return message;
  }
  std::optional<FileTerms> terms = fixed_terms(element_parameters, problem.key);
  if (!terms) terms = fixed_terms(permeability_parameters, problem.key);
  if (!terms) terms = fixed_terms(erosion_parameters, problem.key);
  if (!terms) terms = fixed_terms(critical_state_parameters, problem.key);
  const std::string si_unit = problem.unit == nullptr ? "-" : problem.unit;
  const std::string unit = terms ? terms->unit : si_unit;
  const double value = terms ? problem.value / terms->to_si : problem.value;
  const std::string shown = format_number(value) + (unit == "-" ? "" : " " + unit);
  std::string accepted = problem.accepted != nullptr ? problem.accepted
                         : terms                     ? describe(terms->range, unit)
                                                     : describe(problem.range, si_unit);
  return "key '" + std::string(problem.key) + "' = " + shown + ": accepted " + accepted;
}

}  // namespace suffusion::config
