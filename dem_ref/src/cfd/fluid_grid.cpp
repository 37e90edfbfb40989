#include "suffusion/cfd/fluid_grid.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace suffusion::cfd {

namespace {
using std::numbers::pi;
constexpr int shells = 4;
constexpr int points_per_shell = 16;
}  // namespace

FluidGrid FluidGrid::covering(const Eigen::Vector3d& lower_m, const Eigen::Vector3d& upper_m, double target_cell_m) {
  Eigen::Vector3i cells;
  for (int a = 0; a < 3; ++a) cells[a] = std::max(1, static_cast<int>(std::lround((upper_m[a] - lower_m[a]) / target_cell_m)));
  return covering(lower_m, upper_m, cells);
}

FluidGrid FluidGrid::covering(const Eigen::Vector3d& lower_m, const Eigen::Vector3d& upper_m, const Eigen::Vector3i& cells) {
  FluidGrid grid;
  grid.origin_m = lower_m;
  grid.cells = cells;
  grid.cell_m = (upper_m - lower_m).cwiseQuotient(cells.cast<double>());
  return grid;
}

std::optional<std::size_t> FluidGrid::cell_of(const Eigen::Vector3d& x) const {
  const Eigen::Vector3d local = (x - origin_m).cwiseQuotient(cell_m);
  const Eigen::Vector3i c = local.array().floor().cast<int>();
  if ((c.array() < 0).any() || (c.array() >= cells.array()).any()) return std::nullopt;
  return index(c.x(), c.y(), c.z());
}

Eigen::Vector3d FluidGrid::centre(std::size_t cell) const {
  const auto n = static_cast<std::size_t>(cells.x()), m = static_cast<std::size_t>(cells.y());
  const Eigen::Vector3d ijk(static_cast<double>(cell % n), static_cast<double>(cell / n % m),
                            static_cast<double>(cell / (n * m)));
  return origin_m + cell_m.cwiseProduct((ijk.array() + 0.5).matrix());
}

const std::vector<Eigen::Vector3d>& unit_sphere_parts() {
  static const std::vector<Eigen::Vector3d> parts = [] {
    std::vector<Eigen::Vector3d> points;
    const double golden = pi * (3.0 - std::sqrt(5.0));
    for (int s = 0; s < shells; ++s) {
      // Shell s spans the radii of volume fractions s/4 to (s+1)/4; its points sit at the
      // radius that halves its volume.
      const double radius = std::cbrt((s + 0.5) / shells);
      for (int k = 0; k < points_per_shell; ++k) {
        const double z = 1.0 - (2.0 * k + 1.0) / points_per_shell;
        const double ring = std::sqrt(1.0 - z * z);
        const double angle = golden * k + s;  // turned per shell, so the shells do not line up
        points.emplace_back(radius * ring * std::cos(angle), radius * ring * std::sin(angle), radius * z);
      }
    }
    return points;
  }();
  return parts;
}

namespace {

// One pass of the face exchange; the new values from the old ones only (order-independent).
void smooth(const FluidGrid& grid, std::vector<double>& solid) {
  const std::vector<double> old = solid;
  const Eigen::Vector3i& c = grid.cells;
  for_each_cell(grid, [&](int i, int j, int k) {
    const std::size_t me = grid.index(i, j, k);
    const int ijk[3] = {i, j, k};
    for (int a = 0; a < 3; ++a) {
      if (ijk[a] + 1 >= c[a]) continue;  // each interior face once, from its lower cell
      int n[3] = {i, j, k};
      n[a] += 1;
      const std::size_t other = grid.index(n[0], n[1], n[2]);
      const double flow = (old[other] - old[me]) / 6.0;
      solid[me] += flow;
      solid[other] -= flow;
    }
  });
}

}  // namespace

VoidFraction void_fraction(const FluidGrid& grid, const dem::Particles& particles, double min_fluid_fraction,
                           int smoothing_passes) {
  VoidFraction out;
  out.solid_volume_m3.assign(grid.size(), 0.0);
  const std::vector<Eigen::Vector3d>& parts = unit_sphere_parts();
  const double share = 1.0 / static_cast<double>(parts.size());
  for (std::size_t i = 0; i < particles.size(); ++i) {
    const double r = particles.radius_m[i];
    const double part_volume = share * 4.0 / 3.0 * pi * r * r * r;
    for (const Eigen::Vector3d& u : parts) {
      if (const std::optional<std::size_t> cell = grid.cell_of(particles.position_m[i] + r * u)) {
        out.solid_volume_m3[*cell] += part_volume;
      } else {
        out.outside_volume_m3 += part_volume;
      }
    }
  }
  for (int pass = 0; pass < smoothing_passes; ++pass) smooth(grid, out.solid_volume_m3);
  out.fluid_fraction.resize(grid.size());
  const double volume = grid.cell_volume_m3();
  for (std::size_t c = 0; c < grid.size(); ++c) {
    const double fraction = 1.0 - out.solid_volume_m3[c] / volume;
    out.fluid_fraction[c] = std::clamp(fraction, min_fluid_fraction, 1.0);
    if (fraction < min_fluid_fraction) ++out.clamped_cells;
  }
  return out;
}

}  // namespace suffusion::cfd
