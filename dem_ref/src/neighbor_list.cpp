#include "suffusion/dem/neighbor_list.hpp"

#include <algorithm>
#include <array>
#include <cmath>

namespace suffusion::dem {

bool NeighborList::stale(const Particles& p) const {
  if (built_at_.size() != p.size()) return true;
  const double limit = 0.25 * skin_m_ * skin_m_;  // (skin / 2)^2
  for (std::size_t i = 0; i < p.size(); ++i) {
    if (box_.separation(p.position_m[i], built_at_[i]).squaredNorm() > limit) return true;
  }
  return false;
}

namespace {

// A cell grid over the bounding box of the spheres: cell -> spheres, by counting sort.
struct CellGrid {
  Eigen::Vector3d origin;
  double cell;
  Eigen::Vector3i dims;
  std::vector<std::size_t> start;  // per cell, into members
  std::vector<std::size_t> members;

  Eigen::Vector3d width;  // per axis: cell (open axes) or period / dims (periodic axes)
  Eigen::Vector3i cell_of(const Eigen::Vector3d& x) const {
    Eigen::Vector3i c;
    for (int d = 0; d < 3; ++d) {
      c[d] = std::clamp(static_cast<int>(std::floor((x[d] - origin[d]) / width[d])), 0, dims[d] - 1);
    }
    return c;
  }
  std::size_t index(const Eigen::Vector3i& c) const {
    return (static_cast<std::size_t>(c.z()) * static_cast<std::size_t>(dims.y()) + static_cast<std::size_t>(c.y())) *
               static_cast<std::size_t>(dims.x()) +
           static_cast<std::size_t>(c.x());
  }
};

CellGrid make_grid(const Particles& p, double cell, const PeriodicBox& box) {
  CellGrid g;
  Eigen::Vector3d lo = p.position_m[0], hi = p.position_m[0];
  for (const Eigen::Vector3d& x : p.position_m) {
    lo = lo.cwiseMin(x);
    hi = hi.cwiseMax(x);
  }
  g.cell = cell;
  for (int d = 0; d < 3; ++d) {
    if (box.periodic[d]) {
      // Whole cells across the period (each at least `cell` wide), so that wrapping is exact.
      const double length = box.upper_m[d] - box.lower_m[d];
      g.dims[d] = std::max(1, static_cast<int>(std::floor(length / cell)));
      lo[d] = box.lower_m[d];
    } else {
      g.dims[d] = std::max(1, static_cast<int>(std::ceil((hi[d] - lo[d]) / cell)) + 1);
    }
  }
  g.origin = lo;
  for (int d = 0; d < 3; ++d) {
    g.width[d] = box.periodic[d] ? (box.upper_m[d] - box.lower_m[d]) / g.dims[d] : cell;
  }
  const std::size_t cells = static_cast<std::size_t>(g.dims.x()) * static_cast<std::size_t>(g.dims.y()) *
                            static_cast<std::size_t>(g.dims.z());
  std::vector<std::size_t> of(p.size());
  g.start.assign(cells + 1, 0);
  for (std::size_t i = 0; i < p.size(); ++i) {
    of[i] = g.index(g.cell_of(p.position_m[i]));
    ++g.start[of[i] + 1];
  }
  for (std::size_t c = 0; c < cells; ++c) g.start[c + 1] += g.start[c];
  g.members.resize(p.size());
  std::vector<std::size_t> fill(g.start.begin(), g.start.end() - 1);
  for (std::size_t i = 0; i < p.size(); ++i) g.members[fill[of[i]]++] = i;
  return g;
}

// i owns the pair (i, j) when it is the larger sphere, or the lower index of two equal ones.
bool owns(const Particles& p, std::size_t i, std::size_t j) {
  return p.radius_m[j] < p.radius_m[i] || (p.radius_m[j] == p.radius_m[i] && j > i);
}

}  // namespace

void NeighborList::build(const Particles& p) {
  std::vector<std::size_t> old_start = std::move(row_start_);
  std::vector<std::size_t> old_partner = std::move(partner_);
  std::vector<ContactHistory> old_history = std::move(history_);
  row_start_.assign(p.size() + 1, 0);
  partner_.clear();
  history_.clear();
  if (p.size() == 0) return;

  const double smallest = *std::min_element(p.radius_m.begin(), p.radius_m.end());
  const CellGrid grid = make_grid(p, 2.0 * smallest + skin_m_, box_);
  std::vector<std::size_t> row;
  // The cells of one axis within `reach` of cell c: clamped on open axes; wrapped, each once,
  // on periodic ones.
  std::array<std::vector<int>, 3> axis_cells;
  const auto fill_axis = [&](int d, int c, int reach) {
    std::vector<int>& cells = axis_cells[static_cast<std::size_t>(d)];
    cells.clear();
    const int n = grid.dims[d];
    if (box_.periodic[d]) {
      if (2 * reach + 1 >= n) {
        for (int k = 0; k < n; ++k) cells.push_back(k);
      } else {
        for (int k = c - reach; k <= c + reach; ++k) cells.push_back(((k % n) + n) % n);
      }
    } else {
      for (int k = std::max(0, c - reach); k <= std::min(n - 1, c + reach); ++k) cells.push_back(k);
    }
  };
  for (std::size_t i = 0; i < p.size(); ++i) {
    const double r_i = p.radius_m[i];
    const Eigen::Vector3i c = grid.cell_of(p.position_m[i]);
    for (int d = 0; d < 3; ++d) {
      fill_axis(d, c[d], static_cast<int>(std::ceil((2.0 * r_i + skin_m_) / grid.width[d])));
    }
    row.clear();
    for (int z : axis_cells[2]) {
      for (int y : axis_cells[1]) {
        for (int x : axis_cells[0]) {
          const std::size_t cell = grid.index({x, y, z});
          for (std::size_t k = grid.start[cell]; k < grid.start[cell + 1]; ++k) {
            const std::size_t j = grid.members[k];
            if (!owns(p, i, j)) continue;
            const double reach_ij = r_i + p.radius_m[j] + skin_m_;
            if (box_.separation(p.position_m[i], p.position_m[j]).squaredNorm() < reach_ij * reach_ij) {
              row.push_back(j);
            }
          }
        }
      }
    }
    std::sort(row.begin(), row.end());
    // Histories of pairs that were already listed move along (both rows are sorted).
    std::size_t old_k = i + 1 < old_start.size() ? old_start[i] : 0;
    const std::size_t old_end = i + 1 < old_start.size() ? old_start[i + 1] : 0;
    for (std::size_t j : row) {
      while (old_k < old_end && old_partner[old_k] < j) ++old_k;
      partner_.push_back(j);
      history_.push_back(old_k < old_end && old_partner[old_k] == j ? old_history[old_k] : ContactHistory{});
    }
    row_start_[i + 1] = partner_.size();
  }
  built_at_ = p.position_m;
  ++builds_;
}

}  // namespace suffusion::dem
