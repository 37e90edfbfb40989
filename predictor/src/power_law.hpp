// x^a with its derivative, for x >= 0, private to the predictor's laws.
#pragma once

#include <cmath>
#include <limits>

namespace suffusion::detail {

struct Power {
  double value;       // x^a
  double derivative;  // a x^(a-1); at x = 0 the one-sided limit (+inf when 0 < a < 1)
};

inline Power power(double x, double a) {
  if (x > 0.0) {
    const double value = std::pow(x, a);
    return {value, a * value / x};
  }
  if (a == 0.0) return {1.0, 0.0};
  return {0.0, a > 1.0 ? 0.0 : a == 1.0 ? 1.0 : std::numeric_limits<double>::infinity()};
}

}  // namespace suffusion::detail
