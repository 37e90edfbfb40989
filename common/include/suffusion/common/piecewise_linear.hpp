// A function given by points (x_k, y_k), x strictly increasing: linear between them, held
// before the first and after the last (a head history, a loading path).
#pragma once

#include <algorithm>
#include <vector>

namespace suffusion {

struct PiecewiseLinear {
  std::vector<double> x, y;

  double at(double at_x) const {
    if (x.empty()) return 0.0;
    if (at_x <= x.front()) return y.front();
    if (at_x >= x.back()) return y.back();
    const auto k = static_cast<std::size_t>(std::upper_bound(x.begin(), x.end(), at_x) - x.begin());
    const double w = (at_x - x[k - 1]) / (x[k] - x[k - 1]);
    return y[k - 1] + w * (y[k] - y[k - 1]);
  }
};

}  // namespace suffusion
