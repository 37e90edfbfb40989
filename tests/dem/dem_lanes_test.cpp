// The contact law on several contacts at once (Lanes, lanes.hpp) gives each contact the bits
// of the law on double: contacts drawn at random, sticking and sliding, rolling below and at
// its cap, evaluated on 2 and 4 lanes and one at a time; and a width outside 0, 1, 2, 4 is
// refused. (That whole runs are the same for every width: dem_threads_test.)
#include <gtest/gtest.h>

#include <bit>
#include <cstdint>
#include <random>
#include <vector>

#include "suffusion/dem/hertz_mindlin.hpp"
#include "suffusion/dem/system.hpp"

namespace suffusion::dem {
namespace {

struct Contact {
  double radius_m, mass_kg;
  LawKinematics<double> kinematics;
  LawHistory<double> history;
};

// Grains of 0.3-2 mm and their relative motion: overlaps up to 1 % of R*, speeds up to
// 0.1 m/s, stored histories up to 2 um and 3e-7 N m (about the caps: some beyond them).
std::vector<Contact> random_contacts(int count) {
  std::mt19937_64 random(5);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  const auto vector = [&](double size) { return Vec3<double>{size * unit(random), size * unit(random), size * unit(random)}; };
  std::vector<Contact> contacts;
  for (int k = 0; k < count; ++k) {
    Contact c;
    c.radius_m = 2e-4 + 4e-4 * (1.0 + unit(random));
    c.mass_kg = 2650.0 * 4.19 * c.radius_m * c.radius_m * c.radius_m;
    const Vec3<double> d = vector(1.0);
    c.kinematics = {(1.0 / std::sqrt(squared_norm(d))) * d, 5e-3 * c.radius_m * (1.0 + unit(random)), vector(0.1),
                    vector(50.0)};
    c.history = {vector(2e-6), vector(3e-7)};
    contacts.push_back(c);
  }
  return contacts;
}

void expect_same_bits(double lane, double one, const char* what, int contact) {
  EXPECT_EQ(std::bit_cast<std::uint64_t>(lane), std::bit_cast<std::uint64_t>(one)) << what << ", contact " << contact;
}
void expect_same_bits(const Vec3<double>& lane, const Vec3<double>& one, const char* what, int contact) {
  expect_same_bits(lane.x, one.x, what, contact);
  expect_same_bits(lane.y, one.y, what, contact);
  expect_same_bits(lane.z, one.z, what, contact);
}

template <int W>
Vec3<double> lane_of(const Vec3<Lanes<W>>& v, int l) {
  return {v.x[l], v.y[l], v.z[l]};
}

// Contacts [first, first + W) on W lanes against each on double.
template <int W>
void expect_lanes_match_double(const std::vector<Contact>& contacts, int first, const MaterialPair& m, double dt) {
  Lanes<W> radius, mass;
  LawKinematics<Lanes<W>> kinematics;
  LawHistory<Lanes<W>> history;
  const auto put = [](Vec3<Lanes<W>>& v, int l, const Vec3<double>& x) {
    v.x.v[l] = x.x;
    v.y.v[l] = x.y;
    v.z.v[l] = x.z;
  };
  for (int l = 0; l < W; ++l) {
    const Contact& c = contacts[static_cast<std::size_t>(first + l)];
    radius.v[l] = c.radius_m;
    mass.v[l] = c.mass_kg;
    put(kinematics.normal, l, c.kinematics.normal);
    kinematics.overlap_m.v[l] = c.kinematics.overlap_m;
    put(kinematics.velocity_m_s, l, c.kinematics.velocity_m_s);
    put(kinematics.rolling_rate_rad_s, l, c.kinematics.rolling_rate_rad_s);
    put(history.tangential_displacement_m, l, c.history.tangential_displacement_m);
    put(history.rolling_torque_Nm, l, c.history.rolling_torque_Nm);
  }
  const LawForce<Lanes<W>> f = hertz_mindlin_law(m, radius, mass, kinematics, dt, history);
  for (int l = 0; l < W; ++l) {
    const Contact& c = contacts[static_cast<std::size_t>(first + l)];
    LawHistory<double> one_history = c.history;
    const LawForce<double> one = hertz_mindlin_law(m, c.radius_m, c.mass_kg, c.kinematics, dt, one_history);
    const int k = first + l;
    expect_same_bits(lane_of(f.force_N, l), one.force_N, "force", k);
    expect_same_bits(f.normal_force_N[l], one.normal_force_N, "normal force", k);
    expect_same_bits(lane_of(f.tangential_force_N, l), one.tangential_force_N, "tangential force", k);
    expect_same_bits(lane_of(f.rolling_torque_Nm, l), one.rolling_torque_Nm, "rolling torque", k);
    expect_same_bits(lane_of(history.tangential_displacement_m, l), one_history.tangential_displacement_m,
                     "tangential displacement", k);
    expect_same_bits(lane_of(history.rolling_torque_Nm, l), one_history.rolling_torque_Nm, "rolling spring", k);
    EXPECT_EQ(f.sliding.bits[l] != 0, one.sliding) << "sliding, contact " << k;
  }
}

TEST(ContactLanes, EachLaneHasTheBitsOfTheLawOnDouble) {
  const MaterialPair m = material_pair(Material{}, Material{});  // mu 0.5, mu_r 0.1, e 0.3
  const std::vector<Contact> contacts = random_contacts(64);
  int sliding = 0, rolling_capped = 0;
  for (const Contact& c : contacts) {
    LawHistory<double> h = c.history;
    const LawForce<double> f = hertz_mindlin_law(m, c.radius_m, c.mass_kg, c.kinematics, 2e-7, h);
    sliding += f.sliding ? 1 : 0;
    rolling_capped += squared_norm(c.history.rolling_torque_Nm) != squared_norm(h.rolling_torque_Nm) ? 1 : 0;
  }
  // Both branches of both caps occur, so that the selects are tested both ways.
  EXPECT_GT(sliding, 8);
  EXPECT_LT(sliding, 56);
  EXPECT_GT(rolling_capped, 8);
  for (int first = 0; first < 64; first += 2) expect_lanes_match_double<2>(contacts, first, m, 2e-7);
  for (int first = 0; first < 64; first += 4) expect_lanes_match_double<4>(contacts, first, m, 2e-7);
}

TEST(ContactLanes, AWidthOutsideTheAcceptedOnesIsRefused) {
  Particles p;
  p.add({0, 0, 0}, 1e-3, 2650.0, Grain::coarse);
  DemSettings s;
  s.time_step_s = 1e-7;
  s.contact_lanes = 3;
  try {
    DemSystem system(p, {}, Material{}, Material{}, s);
    FAIL() << "contact lanes 3 accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("accepted: 0 (the most this processor runs), 1, 2, 4"), std::string::npos)
        << e.what();
  }
  s.contact_lanes = 0;
  const int widest = DemSystem(p, {}, Material{}, Material{}, s).contact_lanes();
  EXPECT_TRUE(widest == 2 || widest == 4) << widest;
}

}  // namespace
}  // namespace suffusion::dem
