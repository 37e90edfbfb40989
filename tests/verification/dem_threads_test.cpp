// OpenMP with a fixed thread count is deterministic: two threads, twice, give the same bits.
// Its own binary, run alone (RUN_SERIAL): two threads beside another test on two cores spin.
#include <gtest/gtest.h>

#include <random>

#include "suffusion/dem/system.hpp"

namespace suffusion::dem {
namespace {

constexpr double radius = 1e-3;
constexpr double density = 2650.0;
constexpr double g = 9.81;

// Two threads, twice: the same bits.
TEST(DemThreads, AFixedThreadCountGivesBitIdenticalResults) {
  auto run = [](int threads) {
    std::mt19937_64 random(11);
    std::uniform_real_distribution<double> unit(0.0, 1.0);
    // A loose cloud of coarse and fine grains (size ratio 6) falling onto a plane.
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
    s.gravity_m_s2 = {0, 0, -g};
    DemSystem system(p, {PlaneWall{}}, m, m, s);
    system.run(500);
    EXPECT_GT(system.contacts(), 0u);
    return system.particles().position_m;
  };
  const auto first = run(2);
  const auto second = run(2);
  ASSERT_EQ(first.size(), second.size());
  for (std::size_t i = 0; i < first.size(); ++i) ASSERT_EQ(first[i], second[i]) << i;
}

}  // namespace
}  // namespace suffusion::dem
