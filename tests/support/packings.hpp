// Fixed sphere packings for the fluid tests.
#pragma once

#include <Eigen/Core>
#include <random>
#include <vector>

#include "suffusion/dem/particles.hpp"

namespace suffusion::test {

// A simple cubic lattice of touching spheres of diameter d from the origin: every cell of a
// multiple of d alike, so the flow through it is one-dimensional.
inline dem::Particles lattice(const Eigen::Vector3i& spheres, double d) {
  dem::Particles p;
  for (int k = 0; k < spheres.z(); ++k) {
    for (int j = 0; j < spheres.y(); ++j) {
      for (int i = 0; i < spheres.x(); ++i) p.add(d * Eigen::Vector3d(i + 0.5, j + 0.5, k + 0.5), 0.5 * d, 2650.0, dem::Grain::coarse);
    }
  }
  return p;
}

// Random sequential addition of spheres of diameter d to `solid_fraction` in the box [0, size]
// (seeded); candidates are checked against the spheres in the 27 bins of side d around them.
inline dem::Particles random_packing(const Eigen::Vector3d& size, double d, double solid_fraction, unsigned seed) {
  constexpr double pi = 3.141592653589793238462643383279502884;
  std::mt19937_64 random(seed);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  const Eigen::Vector3i bins = (size / d).array().floor().cast<int>();
  std::vector<std::vector<std::size_t>> bin(static_cast<std::size_t>(bins.prod()));
  auto bin_of = [&](const Eigen::Vector3i& b) {
    return static_cast<std::size_t>(b.x() + bins.x() * (b.y() + bins.y() * b.z()));
  };
  dem::Particles p;
  const double target = solid_fraction * size.prod();
  double solids = 0.0;
  while (solids < target) {
    Eigen::Vector3d x;
    for (int a = 0; a < 3; ++a) x[a] = 0.5 * d + (size[a] - d) * unit(random);
    const Eigen::Vector3i b = (x / d).array().floor().cast<int>().matrix().cwiseMin(bins - Eigen::Vector3i::Ones());
    bool free = true;
    for (int dz = -1; dz <= 1 && free; ++dz) {
      for (int dy = -1; dy <= 1 && free; ++dy) {
        for (int dx = -1; dx <= 1 && free; ++dx) {
          const Eigen::Vector3i c = b + Eigen::Vector3i(dx, dy, dz);
          if ((c.array() < 0).any() || (c.array() >= bins.array()).any()) continue;
          for (const std::size_t j : bin[bin_of(c)]) free = free && (x - p.position_m[j]).squaredNorm() >= d * d;
        }
      }
    }
    if (!free) continue;
    bin[bin_of(b)].push_back(p.add(x, 0.5 * d, 2650.0, dem::Grain::coarse));
    solids += pi / 6.0 * d * d * d;
  }
  return p;
}

}  // namespace suffusion::test
