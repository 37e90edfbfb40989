#include "suffusion/dem/thread_partition.hpp"

#include <algorithm>

namespace suffusion::dem {

ThreadPartition::ThreadPartition(int parts) : share_(static_cast<std::size_t>(parts), 1.0 / parts) {}

void ThreadPartition::split(const NeighborList& list, std::size_t spheres) {
  const std::size_t n = spheres, parts = share_.size();
  const double work = static_cast<double>(n + list.pairs());
  start_.assign(parts + 1, n);
  double share_before = 0.0;
  for (std::size_t part = 0; part < parts; ++part) {
    const auto goal = static_cast<std::size_t>(work * share_before);
    share_before += share_[part];
    std::size_t lo = 0, hi = n;  // the first owner whose work before it reaches the goal
    while (lo < hi) {
      const std::size_t mid = lo + (hi - lo) / 2;
      if (list.begin(mid) + mid < goal) {
        lo = mid + 1;
      } else {
        hi = mid;
      }
    }
    start_[part] = lo;
  }
  late_.assign(n, 0);
  for (std::size_t part = 0; part + 1 < parts; ++part) {
    const std::size_t next = start_[part + 1];
    for (std::size_t k = list.begin(start_[part]); k < list.begin(next); ++k) {
      if (list.partner(k) >= next) late_[list.partner(k)] = 1;
    }
  }
}

// The new shares are the parts' measured rates (work units per second), normalised, averaged
// with the old ones against oscillation. The late spheres follow the cut, so the rates change
// with it.
bool ThreadPartition::rebalance(const std::vector<double>& busy_s) {
  const std::size_t parts = share_.size();
  std::vector<double> rate(parts);
  double rate_sum = 0.0;
  for (std::size_t part = 0; part < parts; ++part) {
    if (!(busy_s[part] > 0.0)) return false;  // a part without work: keep the cut
    rate[part] = share_[part] / busy_s[part];
    rate_sum += rate[part];
  }
  for (std::size_t part = 0; part < parts; ++part) {
    // At least a quarter of an even share: a part slowed by a passing disturbance recovers.
    share_[part] = std::max(0.25 / static_cast<double>(parts), 0.5 * (share_[part] + rate[part] / rate_sum));
  }
  double share_sum = 0.0;
  for (const double share : share_) share_sum += share;
  for (double& share : share_) share /= share_sum;
  return true;
}

}  // namespace suffusion::dem
