// The cut of the force loop's work among its threads: part t owns the spheres (the owners of
// the Verlet list's rows) [start(t), start(t + 1)), and the parts share the work by their
// shares, one unit per owner and one per listed pair (a coarse owner's row is long). A sphere
// that a lower part's pair touches is late: its own part adds its forces after the lower
// parts' (system.cpp says why the forces are then the same bits for any cut).
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

#include "suffusion/dem/neighbor_list.hpp"

namespace suffusion::dem {

class ThreadPartition {
 public:
  ThreadPartition() = default;
  explicit ThreadPartition(int parts);  // even shares

  // Cuts the owners [0, spheres) of `list` by the shares and marks the late spheres: after
  // every change of the list, and at each rebalancing.
  void split(const NeighborList& list, std::size_t spheres);
  // New shares from the parts' busy times since the last cut (one per part, in s): a part
  // that took longer per unit of work gets less. False, the shares kept, when a part had no
  // busy time; then split() is not needed.
  bool rebalance(const std::vector<double>& busy_s);

  std::size_t first(int part) const { return start_[static_cast<std::size_t>(part)]; }
  std::size_t last(int part) const { return start_[static_cast<std::size_t>(part) + 1]; }
  // The first sphere of each part, and the sphere count last.
  const std::vector<std::size_t>& starts() const { return start_; }
  const std::uint8_t* late() const { return late_.data(); }  // 1 per sphere: late or not

 private:
  std::vector<std::size_t> start_;
  std::vector<std::uint8_t> late_;
  std::vector<double> share_;  // of the work units
};

}  // namespace suffusion::dem
