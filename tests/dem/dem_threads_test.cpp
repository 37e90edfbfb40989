// OpenMP is deterministic: two threads, twice, give the same bits, and so do one thread and
// two (each sphere sums its contacts in owner order whatever the thread count), with the
// spheres sorted along a space-filling curve at the list builds too, and so does the contact
// law on one, two or four pairs at once, and any cut of the spheres among the threads.
// Its own binary, run alone (RUN_SERIAL): two threads beside another test on two cores spin.
#include <gtest/gtest.h>

#include <random>
#include <set>

#include "suffusion/dem/system.hpp"

namespace suffusion::dem {
namespace {

constexpr double radius = 1e-3;
constexpr double density = 2650.0;
constexpr double g = 9.81;

// A loose cloud of coarse and fine grains (size ratio 6) falling onto a plane, 500 steps;
// the positions by sphere id, and last the mean contact force and the floor's force (in x).
// cuts: where given, the distinct cuts among the threads seen after each step.
std::vector<Eigen::Vector3d> falling_cloud(int threads, std::size_t sort_min_spheres, int lanes = 0,
                                           int rebalance_every_steps = 50,
                                           std::set<std::vector<std::size_t>>* cuts = nullptr) {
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
  s.rebalance_every_steps = rebalance_every_steps;
  s.gravity_m_s2 = {0, 0, -g};
  DemSystem system(p, {PlaneWall{}}, m, m, s);
  for (int step = 0; step < 500; ++step) {
    system.step();
    if (cuts) cuts->insert(system.part_starts());
  }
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

// The cut re-made after every step by the threads' measured times (which differ from run to
// run), on 2 and 3 threads, against one thread and the cut by work count alone.
TEST(DemThreads, EveryCutAmongTheThreadsGivesBitIdenticalResults) {
  const std::vector<Eigen::Vector3d> one_thread = falling_cloud(1, 0);
  expect_same_bits(one_thread, falling_cloud(2, 0, 0, 0));
  for (const int threads : {2, 3}) {
    std::set<std::vector<std::size_t>> cuts;
    expect_same_bits(one_thread, falling_cloud(threads, 0, 0, 1, &cuts));
    EXPECT_GT(cuts.size(), 10u) << threads << " threads: the cut should move with the measured times";
  }
}

TEST(DemThreads, ANegativeRebalancingIntervalIsRefused) {
  Particles p;
  p.add({0, 0, 0}, radius, density, Grain::coarse, {0, 0, 0});
  DemSettings s;
  s.time_step_s = 1e-7;
  s.rebalance_every_steps = -1;
  try {
    DemSystem system(p, {}, Material{}, Material{}, s);
    FAIL() << "accepted rebalance_every_steps -1";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("accepted: 0 (never) or a count of steps >= 1"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace suffusion::dem
