// An element whose isoparametric map folds over: det J <= 0 at a point of it, from a Newton
// step too long for the mesh. Newton's line search and the time step's cut-back catch this
// type (erosion_model.hpp), as a sign to take a shorter step.
#pragma once

#include <limits>
#include <stdexcept>

namespace suffusion::fem {

class InvertedElement : public std::runtime_error {
 public:
  static constexpr double unknown_time_s = std::numeric_limits<double>::quiet_NaN();
  // element < 0 and time NaN where the thrower does not know them (point_geometry sees the
  // coordinates only); step_start_s is the time at the start of the step that inverted it.
  explicit InvertedElement(double jacobian_determinant, int element = -1, double step_start_s = unknown_time_s);

  // The same fault named with its element and the step's start, by the code that knows them.
  InvertedElement located(int element, double step_start_s) const {
    return InvertedElement(jacobian_determinant_, element, step_start_s);
  }

  double jacobian_determinant() const { return jacobian_determinant_; }
  int element() const { return element_; }
  double step_start_s() const { return step_start_s_; }

 private:
  double jacobian_determinant_;
  int element_;
  double step_start_s_;
};

}  // namespace suffusion::fem
