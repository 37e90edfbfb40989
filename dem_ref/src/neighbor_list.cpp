#include "suffusion/dem/neighbor_list.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <utility>

#ifdef _OPENMP
#include <omp.h>
#endif

namespace suffusion::dem {

void NeighborList::renumber(const std::vector<std::size_t>& new_index, std::size_t kept) {
  // Count the surviving pairs per new owner, place them, then sort each row by partner (a
  // reordering does not keep the partners ascending).
  std::vector<std::size_t> start(kept + 1, 0);
  const auto survives = [&](std::size_t i, std::size_t k) {
    return new_index[i] != removed_sphere && new_index[partner_[k]] != removed_sphere;
  };
  for (std::size_t i = 0; i + 1 < row_start_.size(); ++i) {
    for (std::size_t k = row_start_[i]; k < row_start_[i + 1]; ++k) start[new_index[i] + 1] += survives(i, k);
  }
  for (std::size_t i = 0; i < kept; ++i) start[i + 1] += start[i];
  struct Pair {
    std::size_t partner;
    ContactHistory history;
    std::uint8_t touched;
  };
  std::vector<Pair> pairs(start[kept]);
  std::vector<std::size_t> fill(start.begin(), start.end() - 1);
  for (std::size_t i = 0; i + 1 < row_start_.size(); ++i) {
    for (std::size_t k = row_start_[i]; k < row_start_[i + 1]; ++k) {
      if (survives(i, k)) pairs[fill[new_index[i]]++] = {new_index[partner_[k]], history_[k], touched_[k]};
    }
  }
  partner_.resize(pairs.size());
  history_.resize(pairs.size());
  touched_.resize(pairs.size());
  for (std::size_t i = 0; i < kept; ++i) {
    const auto first = pairs.begin() + static_cast<std::ptrdiff_t>(start[i]);
    const auto last = pairs.begin() + static_cast<std::ptrdiff_t>(start[i + 1]);
    std::sort(first, last, [](const Pair& a, const Pair& b) { return a.partner < b.partner; });
    for (std::size_t k = start[i]; k < start[i + 1]; ++k) {
      partner_[k] = pairs[k].partner;
      history_[k] = pairs[k].history;
      touched_[k] = pairs[k].touched;
    }
  }
  row_start_ = std::move(start);
  index_owners();
}

void NeighborList::index_owners() {
  owner_.resize(partner_.size());
  for (std::size_t i = 0; i + 1 < row_start_.size(); ++i) {
    std::fill(owner_.begin() + static_cast<std::ptrdiff_t>(row_start_[i]),
              owner_.begin() + static_cast<std::ptrdiff_t>(row_start_[i + 1]), i);
  }
}

void NeighborList::moved(double largest_squared_displacement_m2) {
  largest_displacement_m_ += std::sqrt(largest_squared_displacement_m2);
}

bool NeighborList::due() const { return builds_ == 0 || largest_displacement_m_ > 0.5 * skin_m_; }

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
  // At most about 8 cells per sphere: a few far-flung spheres must not blow up the grid (the
  // cells then grow, which costs time, not correctness).
  const Eigen::Vector3d extent = (hi - lo).cwiseMax(cell);
  const double budget = 8.0 * static_cast<double>(p.size()) + 27.0;
  cell = std::max(cell, std::cbrt(extent.prod() / budget));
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

// i owns the pair (i, j) when it is the larger sphere, or the lower id of two equal ones.
bool owns(const Particles& p, std::size_t i, std::size_t j) {
  return p.radius_m[j] < p.radius_m[i] || (p.radius_m[j] == p.radius_m[i] && p.id[j] > p.id[i]);
}

// Cells as wide as the pairs of the small spheres reach: 2 r + skin for the radius below
// which 90 % of the spheres lie, so that most spheres scan 27 cells.
CellGrid fine_grid(const Particles& p, double skin_m, const PeriodicBox& box) {
  std::vector<double> radii = p.radius_m;
  const auto quantile = radii.begin() + static_cast<std::ptrdiff_t>(0.9 * static_cast<double>(p.size() - 1));
  std::nth_element(radii.begin(), quantile, radii.end());
  return make_grid(p, 2.0 * *quantile + skin_m, box);
}

// The bits of x spread to every third bit. Only 21 bits per axis count: a grid wider than 2^21
// cells along an axis loses locality there, not correctness.
std::uint64_t spread_bits(std::uint64_t x) {
  x &= 0x1fffff;
  x = (x | x << 32) & 0x1f00000000ffffULL;
  x = (x | x << 16) & 0x1f0000ff0000ffULL;
  x = (x | x << 8) & 0x100f00f00f00f00fULL;
  x = (x | x << 4) & 0x10c30c30c30c30c3ULL;
  x = (x | x << 2) & 0x1249249249249249ULL;
  return x;
}

std::uint64_t morton_key(const Eigen::Vector3i& c) {
  return spread_bits(static_cast<std::uint64_t>(c.x())) | spread_bits(static_cast<std::uint64_t>(c.y())) << 1 |
         spread_bits(static_cast<std::uint64_t>(c.z())) << 2;
}

}  // namespace

void NeighborList::build(const Particles& p, int threads) {
  const std::vector<std::size_t> old_start = std::move(row_start_);
  const std::vector<std::size_t> old_partner = std::move(partner_);
  const std::vector<ContactHistory> old_history = std::move(history_);
  const std::vector<std::uint8_t> old_touched = std::move(touched_);
  const std::size_t n = p.size();
  row_start_.assign(n + 1, 0);
  partner_.clear();
  history_.clear();
  touched_.clear();
  if (n == 0) return;
  const CellGrid grid = fine_grid(p, skin_m_, box_);

  // Threads list rows in interleaved chunks of owners (coarse owners have long rows and
  // tend to come together); each row is recorded as (thread, offset) and the rows are then
  // joined in owner order, so the list does not depend on the thread count.
  std::vector<std::vector<std::size_t>> block_partner(static_cast<std::size_t>(threads));
  std::vector<std::vector<ContactHistory>> block_history(static_cast<std::size_t>(threads));
  std::vector<std::vector<std::uint8_t>> block_touched(static_cast<std::size_t>(threads));
  std::vector<std::size_t> row_thread(n), row_offset(n);
#pragma omp parallel num_threads(threads)
  {
#ifdef _OPENMP
    const auto t = static_cast<std::size_t>(omp_get_thread_num());
#else
    const std::size_t t = 0;
#endif
    std::vector<std::size_t>& partners = block_partner[t];
    std::vector<ContactHistory>& histories = block_history[t];
    std::vector<std::uint8_t>& touched = block_touched[t];
    std::vector<std::size_t> row;
    std::array<std::vector<int>, 3> axis_cells;
    // Per listed cell, the squared gap along the axis between the sphere's centre and the cell
    // (0 where the cells wrap onto themselves): a cell whose gaps sum beyond the sphere's reach
    // holds no partner, which spares the coarse grains about half of their wide block.
    std::array<std::vector<double>, 3> axis_gap;
    // The cells of one axis within `reach` cells of cell c, the one of centre coordinate x:
    // clamped on open axes; wrapped, each once, on periodic ones.
    const auto fill_axis = [&](int d, int c, int reach, double x) {
      std::vector<int>& cells = axis_cells[static_cast<std::size_t>(d)];
      std::vector<double>& gaps = axis_gap[static_cast<std::size_t>(d)];
      cells.clear();
      gaps.clear();
      const int count = grid.dims[d];
      const auto list = [&](int k, int cell) {
        const double lower = grid.origin[d] + k * grid.width[d];
        const double gap = std::max({0.0, lower - x, x - (lower + grid.width[d])});
        cells.push_back(cell);
        gaps.push_back(gap * gap);
      };
      if (box_.periodic[d]) {
        if (2 * reach + 1 >= count) {
          for (int k = 0; k < count; ++k) {
            cells.push_back(k);
            gaps.push_back(0.0);
          }
        } else {
          for (int k = c - reach; k <= c + reach; ++k) list(k, ((k % count) + count) % count);
        }
      } else {
        for (int k = std::max(0, c - reach); k <= std::min(count - 1, c + reach); ++k) list(k, k);
      }
    };
#pragma omp for schedule(static, 64)
    for (std::size_t i = 0; i < n; ++i) {
      row_thread[i] = t;
      row_offset[i] = partners.size();
      const double r_i = p.radius_m[i];
      const Eigen::Vector3i c = grid.cell_of(p.position_m[i]);
      const double reach_m = 2.0 * r_i + skin_m_;  // to the farthest partner it can own
      for (int d = 0; d < 3; ++d) {
        fill_axis(d, c[d], static_cast<int>(std::ceil(reach_m / grid.width[d])), p.position_m[i][d]);
      }
      // A margin for the rounding of the cell coordinates.
      const double reach_squared = std::pow(reach_m + 1e-9 * grid.cell, 2);
      row.clear();
      for (std::size_t kz = 0; kz < axis_cells[2].size(); ++kz) {
        for (std::size_t ky = 0; ky < axis_cells[1].size(); ++ky) {
          const double gap_zy = axis_gap[2][kz] + axis_gap[1][ky];
          if (gap_zy > reach_squared) continue;
          for (std::size_t kx = 0; kx < axis_cells[0].size(); ++kx) {
            if (gap_zy + axis_gap[0][kx] > reach_squared) continue;
            const std::size_t cell = grid.index({axis_cells[0][kx], axis_cells[1][ky], axis_cells[2][kz]});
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
        const bool listed = old_k < old_end && old_partner[old_k] == j;
        partners.push_back(j);
        histories.push_back(listed ? old_history[old_k] : ContactHistory{});
        touched.push_back(listed ? old_touched[old_k] : 0);
      }
      row_start_[i + 1] = row.size();  // the row's length, summed below
    }
  }
  for (std::size_t i = 0; i < n; ++i) row_start_[i + 1] += row_start_[i];
  partner_.resize(row_start_[n]);
  owner_.resize(row_start_[n]);
  history_.resize(row_start_[n]);
  touched_.resize(row_start_[n]);
#pragma omp parallel for num_threads(threads) schedule(static, 64)
  for (std::size_t i = 0; i < n; ++i) {
    const std::size_t length = row_start_[i + 1] - row_start_[i];
    const auto from = static_cast<std::ptrdiff_t>(row_offset[i]);
    const auto to = static_cast<std::ptrdiff_t>(row_start_[i]);
    std::copy_n(block_partner[row_thread[i]].begin() + from, length, partner_.begin() + to);
    std::fill_n(owner_.begin() + to, length, i);
    std::copy_n(block_history[row_thread[i]].begin() + from, length, history_.begin() + to);
    std::copy_n(block_touched[row_thread[i]].begin() + from, length, touched_.begin() + to);
  }
  largest_displacement_m_ = 0.0;
  ++builds_;
}

std::vector<std::size_t> NeighborList::locality_order(const Particles& p) const {
  const CellGrid grid = fine_grid(p, skin_m_, box_);
  std::vector<std::pair<std::uint64_t, std::size_t>> keyed(p.size());
  for (std::size_t i = 0; i < p.size(); ++i) keyed[i] = {morton_key(grid.cell_of(p.position_m[i])), i};
  std::sort(keyed.begin(), keyed.end());
  std::vector<std::size_t> order(p.size());
  for (std::size_t k = 0; k < p.size(); ++k) order[k] = keyed[k].second;
  return order;
}

}  // namespace suffusion::dem
