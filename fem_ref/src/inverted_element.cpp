#include "suffusion/fem/inverted_element.hpp"

#include <cmath>
#include <sstream>
#include <string>

#include "suffusion/predictor/conventions.hpp"

namespace suffusion::fem {

namespace {

std::string describe(double jacobian_determinant, int element, double step_start_s) {
  std::ostringstream s;
  s << "inverted element";
  if (element >= 0) s << ' ' << element;
  s << ": Jacobian determinant " << jacobian_determinant << " <= 0";
  if (!std::isnan(step_start_s)) s << " in the step from t = " << step_start_s << " s (" << step_start_s / units::day << " d)";
  return s.str();
}

}  // namespace

InvertedElement::InvertedElement(double jacobian_determinant, int element, double step_start_s)
    : std::runtime_error(describe(jacobian_determinant, element, step_start_s)),
      jacobian_determinant_(jacobian_determinant),
      element_(element),
      step_start_s_(step_start_s) {}

}  // namespace suffusion::fem
