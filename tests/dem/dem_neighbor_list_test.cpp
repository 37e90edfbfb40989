// The contact candidates against brute force: on gap-graded spheres (size ratio 6, as in the
// thesis' mixtures) placed at random, in an open box and in a periodic one, the Verlet list
// holds every pair whose surfaces are closer than the skin, each once under its owner (the
// larger sphere, or the lower id), and no other pair. Exact: the list is a set, compared whole.
#include <gtest/gtest.h>

#include <random>
#include <set>
#include <utility>

#include "suffusion/dem/neighbor_list.hpp"

namespace suffusion::dem {
namespace {

using PairSet = std::set<std::pair<std::size_t, std::size_t>>;

// 30 coarse grains of 0.9-1.0 mm radius and 1500 fines of 0.15-0.165 mm in a 6 mm cube; the
// random positions overlap freely (the list does not care).
Particles gap_graded_spheres(double side_m) {
  std::mt19937_64 random(7);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  Particles p;
  for (int k = 0; k < 1530; ++k) {
    const bool coarse = k % 51 == 0;
    const double r = coarse ? 0.9e-3 + 0.1e-3 * unit(random) : 0.15e-3 + 0.015e-3 * unit(random);
    p.add(side_m * Eigen::Vector3d(unit(random), unit(random), unit(random)), r, 2650.0,
          coarse ? Grain::coarse : Grain::fine);
  }
  return p;
}

PairSet brute_force_pairs(const Particles& p, double skin_m, const PeriodicBox& box) {
  PairSet pairs;
  for (std::size_t i = 0; i < p.size(); ++i) {
    for (std::size_t j = 0; j < p.size(); ++j) {
      const bool owns = p.radius_m[j] < p.radius_m[i] || (p.radius_m[j] == p.radius_m[i] && p.id[j] > p.id[i]);
      const double reach = p.radius_m[i] + p.radius_m[j] + skin_m;
      if (i != j && owns && box.separation(p.position_m[i], p.position_m[j]).squaredNorm() < reach * reach) {
        pairs.insert({i, j});
      }
    }
  }
  return pairs;
}

PairSet listed_pairs(const NeighborList& list) {
  PairSet pairs;
  for (std::size_t i = 0; i < list.owners(); ++i) {
    for (std::size_t k = list.begin(i); k < list.end(i); ++k) {
      EXPECT_TRUE(pairs.insert({i, list.partner(k)}).second) << "pair " << i << "-" << list.partner(k) << " twice";
    }
  }
  return pairs;
}

void expect_list_equals_brute_force(const PeriodicBox& box, int threads) {
  constexpr double side_m = 6e-3, skin_m = 1e-4;
  const Particles p = gap_graded_spheres(side_m);
  NeighborList list(skin_m, box);
  list.build(p, threads);
  const PairSet expected = brute_force_pairs(p, skin_m, box);
  ASSERT_GT(expected.size(), 1000u);
  EXPECT_EQ(listed_pairs(list), expected);
}

TEST(DemNeighborList, HoldsExactlyThePairsWithinReachInAnOpenBox) { expect_list_equals_brute_force({}, 1); }

TEST(DemNeighborList, HoldsExactlyThePairsWithinReachAcrossPeriodicBoundaries) {
  PeriodicBox box;
  box.upper_m = Eigen::Vector3d::Constant(6e-3);
  box.periodic = {true, true, false};
  expect_list_equals_brute_force(box, 1);
  box.periodic = {true, true, true};
  expect_list_equals_brute_force(box, 2);
}

}  // namespace
}  // namespace suffusion::dem
