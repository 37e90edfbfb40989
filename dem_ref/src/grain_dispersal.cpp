#include "suffusion/dem/grain_dispersal.hpp"

#include <cmath>
#include <numbers>
#include <random>
#include <stdexcept>
#include <string>
#include <unordered_map>
#include <vector>

namespace suffusion::dem {

namespace {

using std::numbers::pi;

// Uniform in [0, 1) from the top 53 bits: the same numbers on every standard library
// (std::uniform_real_distribution is implementation-defined).
class Uniform {
 public:
  explicit Uniform(std::uint64_t seed) : engine_(seed) {}
  double operator()() { return static_cast<double>(engine_() >> 11) * 0x1.0p-53; }
  double operator()(double lo, double hi) { return lo + (hi - lo) * (*this)(); }

 private:
  std::mt19937_64 engine_;
};

double sphere_volume(double diameter) { return pi / 6.0 * diameter * diameter * diameter; }

void check(const Grading& g, double solid_fraction, double height_to_width) {
  auto fail = [](const std::string& what) { throw std::invalid_argument("grain dispersal: " + what); };
  if (!(g.coarse_diameter_min_m > 0.0 && g.coarse_diameter_min_m <= g.coarse_diameter_max_m)) {
    fail("coarse diameters must satisfy 0 < min <= max");
  }
  if (!(g.fine_diameter_min_m > 0.0 && g.fine_diameter_min_m <= g.fine_diameter_max_m)) {
    fail("fine diameters must satisfy 0 < min <= max");
  }
  if (!(g.fine_diameter_max_m < g.coarse_diameter_min_m)) fail("the fines must be smaller than the coarse grains");
  if (!(g.fines_content > 0.0 && g.fines_content < 1.0)) fail("fines content must lie in (0, 1)");
  if (!(g.density_kg_m3 > 0.0)) fail("density must be > 0");
  if (g.coarse_grains == 0) fail("at least one coarse grain is needed");
  if (!(solid_fraction > 0.0 && solid_fraction <= 0.45)) {
    fail("solid fraction must lie in (0, 0.45]: random placement jams above that");
  }
  if (!(height_to_width > 0.0)) fail("height to width must be > 0");
}

// Cells of the largest diameter: an overlap can only come from the 27 cells around a point.
class OccupancyGrid {
 public:
  OccupancyGrid(const Eigen::Vector3d& lower, double cell) : lower_(lower), cell_(cell) {}

  bool overlaps(const Particles& p, const Eigen::Vector3d& x, double r) const {
    const Eigen::Vector3i c = cell_of(x);
    for (int dx = -1; dx <= 1; ++dx) {
      for (int dy = -1; dy <= 1; ++dy) {
        for (int dz = -1; dz <= 1; ++dz) {
          const auto found = cells_.find(key(c + Eigen::Vector3i(dx, dy, dz)));
          if (found == cells_.end()) continue;
          for (const std::size_t j : found->second) {
            const double touch = r + p.radius_m[j];
            if ((x - p.position_m[j]).squaredNorm() < touch * touch) return true;
          }
        }
      }
    }
    return false;
  }
  void insert(const Eigen::Vector3d& x, std::size_t index) { cells_[key(cell_of(x))].push_back(index); }

 private:
  Eigen::Vector3i cell_of(const Eigen::Vector3d& x) const {
    return ((x - lower_) / cell_).array().floor().cast<int>();
  }
  static std::uint64_t key(const Eigen::Vector3i& c) {
    const auto bits = [](int v) { return static_cast<std::uint64_t>(static_cast<std::uint32_t>(v + (1 << 20))) & 0x1fffff; };
    return bits(c.x()) | bits(c.y()) << 21 | bits(c.z()) << 42;
  }
  Eigen::Vector3d lower_;
  double cell_;
  std::unordered_map<std::uint64_t, std::vector<std::size_t>> cells_;
};

}  // namespace

DispersedSample disperse_grains(const Grading& g, double solid_fraction, double height_to_width,
                                std::uint64_t seed) {
  check(g, solid_fraction, height_to_width);
  Uniform uniform(seed);

  // Diameters first: the solid volume fixes the box.
  std::vector<double> coarse(g.coarse_grains), fines;
  double coarse_volume = 0.0;
  for (double& d : coarse) {
    d = uniform(g.coarse_diameter_min_m, g.coarse_diameter_max_m);
    coarse_volume += sphere_volume(d);
  }
  // Solid density is common, so mass shares are volume shares.
  const double fines_volume_target = coarse_volume * g.fines_content / (1.0 - g.fines_content);
  double fines_volume = 0.0;
  while (true) {
    const double d = uniform(g.fine_diameter_min_m, g.fine_diameter_max_m);
    // Stop at whichever count lands nearer the target.
    if (fines_volume + 0.5 * sphere_volume(d) > fines_volume_target) break;
    fines.push_back(d);
    fines_volume += sphere_volume(d);
  }

  DispersedSample sample;
  sample.solid_volume_m3 = coarse_volume + fines_volume;
  sample.fines_content = fines_volume / sample.solid_volume_m3;
  const double width = std::cbrt(sample.solid_volume_m3 / (solid_fraction * height_to_width));
  sample.lower_m = Eigen::Vector3d::Zero();
  sample.upper_m = Eigen::Vector3d(width, width, height_to_width * width);

  OccupancyGrid grid(sample.lower_m, g.coarse_diameter_max_m);
  constexpr int attempts_per_grain = 10000;
  auto place = [&](double diameter, Grain grain) {
    const double r = 0.5 * diameter;
    for (int attempt = 0; attempt < attempts_per_grain; ++attempt) {
      Eigen::Vector3d x;
      for (int a = 0; a < 3; ++a) x[a] = uniform(sample.lower_m[a] + r, sample.upper_m[a] - r);
      if (grid.overlaps(sample.particles, x, r)) continue;
      grid.insert(x, sample.particles.add(x, r, g.density_kg_m3, grain));
      return;
    }
    throw std::runtime_error("grain dispersal: no free place for grain " +
                             std::to_string(sample.particles.size() + 1) + " of " +
                             std::to_string(coarse.size() + fines.size()) + " after " +
                             std::to_string(attempts_per_grain) +
                             " random tries; lower the initial solid fraction");
  };
  for (const double d : coarse) place(d, Grain::coarse);
  for (const double d : fines) place(d, Grain::fine);
  return sample;
}

}  // namespace suffusion::dem
