// Contact candidates: a Verlet list with a skin, built on a cell grid sized by the FINE grains,
// in which each pair is searched for by its larger sphere only (ties: the lower id, so that
// reordering the spheres never swaps a pair's sides). A fine
// grain then scans 27-125 small cells for fine partners, and only the few coarse grains scan
// the wider neighbourhood their size needs, so the size ratio 6 of these mixtures costs no
// more than a monodisperse packing of fines. The list is rebuilt when a sphere may have moved
// more than half the skin; contact histories move with their pairs across rebuilds.
//
// Storage: compressed rows, one row per owner (the larger sphere of its pairs), partners in
// ascending order, and the owner of each pair beside it (the force loop runs over the pairs
// flat); the history of pair k is histories[k], and touched(k) says whether the pair
// touched at its last evaluation (only then can its history be nonzero: the force loop resets
// a history when its pair parts, and a flag spares it rewriting the histories of the many
// listed pairs that do not touch).
#pragma once

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <vector>

#include "suffusion/dem/hertz_mindlin.hpp"
#include "suffusion/dem/particles.hpp"

namespace suffusion::dem {

// An optional periodic box: along each periodic axis, positions stay in [lower, upper) and
// distances are taken to the nearest image.
struct PeriodicBox {
  Eigen::Vector3d lower_m = Eigen::Vector3d::Zero();
  Eigen::Vector3d upper_m = Eigen::Vector3d::Zero();
  Eigen::Matrix<bool, 3, 1> periodic = Eigen::Matrix<bool, 3, 1>::Constant(false);

  bool any() const { return periodic.any(); }
  // x_i - x_j, to the nearest image, for positions inside the box (as wrap() keeps them):
  // then |d| < length, and one correction by a period suffices.
  Eigen::Vector3d separation(const Eigen::Vector3d& xi, const Eigen::Vector3d& xj) const {
    Eigen::Vector3d d = xi - xj;
    for (int a = 0; a < 3; ++a) {
      if (periodic[a]) {
        const double length = upper_m[a] - lower_m[a];
        if (d[a] > 0.5 * length) {
          d[a] -= length;
        } else if (d[a] < -0.5 * length) {
          d[a] += length;
        }
      }
    }
    return d;
  }
  void wrap(Eigen::Vector3d& x) const {
    for (int a = 0; a < 3; ++a) {
      // Only a sphere that left the box pays for the division.
      if (periodic[a] && (x[a] < lower_m[a] || x[a] >= upper_m[a])) {
        const double length = upper_m[a] - lower_m[a];
        x[a] -= length * std::floor((x[a] - lower_m[a]) / length);
      }
    }
  }
};

class NeighborList {
 public:
  explicit NeighborList(double skin_m, const PeriodicBox& box = {}) : skin_m_(skin_m), box_(box) {}

  // The time loop reports the largest step of any sphere; the sum of those since the last
  // build bounds every sphere's displacement, and a rebuild is due (or none was made yet)
  // once it exceeds half the skin.
  void moved(double largest_squared_displacement_m2);
  bool due() const;
  void build(const Particles& particles, int threads = 1);
  // The periodic cell changed (DemSystem::scale_periodic_cell): it counts from the next build.
  void set_box(const PeriodicBox& box) { box_ = box; }
  // Spheres were removed or reordered: sphere i is now new_index[i] (removed_sphere for a
  // removed one). Keeps the surviving pairs' histories for the next build.
  static constexpr std::size_t removed_sphere = static_cast<std::size_t>(-1);
  void renumber(const std::vector<std::size_t>& new_index, std::size_t kept);
  // An order of the spheres along a Morton curve over the cells of the list's grid (ties: the
  // current index), so that spheres close in space are close in memory: a deterministic
  // function of the positions and radii.
  std::vector<std::size_t> locality_order(const Particles& particles) const;

  std::size_t owners() const { return row_start_.empty() ? 0 : row_start_.size() - 1; }
  std::size_t begin(std::size_t owner) const { return row_start_[owner]; }  // owner <= owners()
  std::size_t end(std::size_t owner) const { return row_start_[owner + 1]; }
  std::size_t partner(std::size_t pair) const { return partner_[pair]; }
  ContactHistory& history(std::size_t pair) { return history_[pair]; }
  const ContactHistory& history(std::size_t pair) const { return history_[pair]; }
  std::uint8_t& touched(std::size_t pair) { return touched_[pair]; }
  // The partners, owners and touched flags of all pairs, for the force loop.
  const std::size_t* partner_data() const { return partner_.data(); }
  const std::size_t* owner_data() const { return owner_.data(); }
  std::uint8_t* touched_data() { return touched_.data(); }
  std::size_t pairs() const { return partner_.size(); }
  long builds() const { return builds_; }
  double skin_m() const { return skin_m_; }

 private:
  friend struct StateAccess;  // checkpoint and restore (system_checkpoint.cpp)
  void index_owners();
  double skin_m_;
  PeriodicBox box_;
  std::vector<std::size_t> row_start_;
  std::vector<std::size_t> partner_;
  std::vector<std::size_t> owner_;  // per pair: its row, derived from row_start_
  std::vector<ContactHistory> history_;
  std::vector<std::uint8_t> touched_;  // per pair, 0 or 1
  double largest_displacement_m_ = 0.0;    // bound since the last build
  long builds_ = 0;
};

}  // namespace suffusion::dem
