// OpenMP is deterministic: two threads, twice, give the same bits, and so do one thread and
// two (each sphere sums its contacts in owner order whatever the thread count), with the
// spheres sorted along a space-filling curve at the list builds too, and so does the contact
// law on one, two or four pairs at once.
// Its own binary, run alone (RUN_SERIAL): two threads beside another test on two cores spin.
#include <gtest/gtest.h>

#include <random>

#include "suffusion/dem/system.hpp"

namespace suffusion::dem {
namespace {

constexpr double radius = 1e-3;
constexpr double density = 2650.0;
constexpr double g = 9.81;

// A loose cloud of coarse and fine grains (size ratio 6) falling onto a plane, 500 steps;
// the positions by sphere id, and last the mean contact force and the floor's force (in x).
std::vector<Eigen::Vector3d> falling_cloud(int threads, std::size_t sort_min_spheres, int lanes = 0) {
  std::mt19937_64 random(11);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  Particles p;
  for (int k = 0; k < 300; ++k) {
    const bool coarse = k % 10 == 0;
    p.add({0.01 * unit(random), 0.01 * unit(random), 0.002 + 0.01 * unit(random)},
          coarse ? radius : radius / 6.0, density, coarse ? Grain::coarse : Grain::fine,
          {0.0, 0.0, -0.5 - unit(random)});
  }
  Material m;
  DemSettings s;
  s.time_step_s = 1e-7;
  s.threads = threads;
  s.sort_min_spheres = sort_min_spheres;
  s.contact_lanes = lanes;
  s.gravity_m_s2 = {0, 0, -g};
  DemSystem system(p, {PlaneWall{}}, m, m, s);
  system.run(500);
  EXPECT_GT(system.contacts(), 0u);
  const Particles& q = system.particles();
  std::vector<Eigen::Vector3d> by_id(q.size());
  for (std::size_t i = 0; i < q.size(); ++i) by_id.at(q.id[i]) = q.position_m[i];
  by_id.emplace_back(system.mean_contact_force_N(), system.walls()[0].normal_force_N, 0.0);
  return by_id;
}

void expect_same_bits(const std::vector<Eigen::Vector3d>& first, const std::vector<Eigen::Vector3d>& second) {
  ASSERT_EQ(first.size(), second.size());
  for (std::size_t i = 0; i < first.size(); ++i) ASSERT_EQ(first[i], second[i]) << i;
}

TEST(DemThreads, AFixedThreadCountGivesBitIdenticalResults) {
  expect_same_bits(falling_cloud(2, 0), falling_cloud(2, 0));
}

TEST(DemThreads, OneAndTwoThreadsGiveBitIdenticalResults) {
  expect_same_bits(falling_cloud(1, 0), falling_cloud(2, 0));
  expect_same_bits(falling_cloud(1, 1000), falling_cloud(2, 1000));  // unsorted
}

// The contact law on 1, 2 and (where the processor runs it) 4 touching pairs at once.
TEST(DemThreads, EveryContactLaneWidthGivesBitIdenticalResults) {
  const std::vector<Eigen::Vector3d> one_at_a_time = falling_cloud(1, 0, 1);
  expect_same_bits(one_at_a_time, falling_cloud(1, 0, 2));
  expect_same_bits(one_at_a_time, falling_cloud(2, 0, 0));  // the widest, on two threads
}

}  // namespace
}  // namespace suffusion::dem
