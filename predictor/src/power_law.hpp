// x^a, and x^a with its derivative for x >= 0, private to the predictor's laws.
#pragma once

#include <cmath>
#include <limits>

namespace suffusion::detail {

// x^a; integral exponents up to 64 by repeated squaring (Table 6.4 has m_k = 4, so 12 in
// Eq 6.16, c_e = 8, n_p = n_d = 1), which is several times cheaper than std::pow and agrees
// with it to a few ulp; any other exponent by std::pow.
inline double integer_aware_pow(double x, double a) {
  if (a == std::floor(a) && std::fabs(a) <= 64.0) {
    auto n = static_cast<unsigned>(std::fabs(a));
    double result = 1.0;
    double base = x;
    while (n != 0) {
      if (n & 1u) result *= base;
      base *= base;
      n >>= 1;
    }
    return a < 0.0 ? 1.0 / result : result;
  }
  return std::pow(x, a);
}

struct Power {
  double value;       // x^a
  double derivative;  // a x^(a-1); at x = 0 the one-sided limit (+inf when 0 < a < 1)
};

inline Power power(double x, double a) {
  if (x > 0.0) {
    const double value = integer_aware_pow(x, a);
    return {value, a * value / x};
  }
  if (a == 0.0) return {1.0, 0.0};
  return {0.0, a > 1.0 ? 0.0 : a == 1.0 ? 1.0 : std::numeric_limits<double>::infinity()};
}

}  // namespace suffusion::detail
