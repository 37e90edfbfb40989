// The structured fluid grid of the unresolved CFD-DEM (thesis §2.3.2, Fig 3.6): box cells of
// sides (hx, hy, hz) (about the coarse diameter: thesis 2 mm, 6 fine diameters) on a box from
// `origin`, cells (nx, ny, nz), numbered x fastest.
//
// Void fraction by division (the "divided" scheme of public CFD-DEM codes): each sphere is
// cut into equal-volume parts, 4 shells of equal volume with 16 points each on a Fibonacci
// spiral, and each part's volume goes to the cell its point lies in. The solid volume on the
// grid therefore equals the spheres' volume exactly (up to parts outside the grid, which are
// reported), and a sphere cut by cell faces shares its volume among the cells it spans.
// Optional smoothing passes then exchange solid volume across every interior face, a sixth of
// the difference of the two cells per pass: pairwise, so the total is kept to round-off, and
// the grain-scale noise of cells barely larger than the coarse grains is evened out. The fluid
// fraction is finally clamped to [min_fluid_fraction, 1]: drag laws have no meaning (and
// return NaN) outside it; the clamped cells are counted.
#pragma once

#include <Eigen/Core>
#include <cstddef>
#include <optional>
#include <vector>

#include "suffusion/dem/particles.hpp"

namespace suffusion::cfd {

struct FluidGrid {
  Eigen::Vector3d origin_m = Eigen::Vector3d::Zero();
  Eigen::Vector3d cell_m = Eigen::Vector3d::Constant(2e-3);
  Eigen::Vector3i cells = Eigen::Vector3i::Ones();

  // The grid of cells about `target_cell_m` on a side that fills the box [lower, upper].
  static FluidGrid covering(const Eigen::Vector3d& lower_m, const Eigen::Vector3d& upper_m, double target_cell_m);
  // The grid of `cells` that fills the box [lower, upper].
  static FluidGrid covering(const Eigen::Vector3d& lower_m, const Eigen::Vector3d& upper_m, const Eigen::Vector3i& cells);

  std::size_t size() const { return static_cast<std::size_t>(cells.prod()); }
  double cell_volume_m3() const { return cell_m.prod(); }
  std::size_t index(int i, int j, int k) const {
    return static_cast<std::size_t>(i + cells.x() * (j + cells.y() * k));
  }
  std::optional<std::size_t> cell_of(const Eigen::Vector3d& x) const;
  Eigen::Vector3d centre(std::size_t cell) const;
};

// Calls visit(i, j, k) for every cell, x fastest (the cells' numbering).
template <class Visit>
void for_each_cell(const FluidGrid& grid, Visit&& visit) {
  for (int k = 0; k < grid.cells.z(); ++k) {
    for (int j = 0; j < grid.cells.y(); ++j) {
      for (int i = 0; i < grid.cells.x(); ++i) visit(i, j, k);
    }
  }
}

struct VoidFraction {
  std::vector<double> fluid_fraction;   // per cell, clamped
  std::vector<double> solid_volume_m3;  // per cell, before clamping
  std::size_t clamped_cells = 0;
  double outside_volume_m3 = 0.0;       // solid volume that fell outside the grid
};

// The sample points of a unit sphere, each standing for 1/64 of its volume.
const std::vector<Eigen::Vector3d>& unit_sphere_parts();

VoidFraction void_fraction(const FluidGrid& grid, const dem::Particles& particles, double min_fluid_fraction = 0.2,
                           int smoothing_passes = 0);

}  // namespace suffusion::cfd
