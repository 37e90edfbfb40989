// DEM throughput on a gap-graded periodic packing, the same case as the LIGGGHTS baseline
// (tests/bench/liggghts/in.gapgraded): E 1e8 Pa, nu 0.3, mu 0.5, e 0.3, rolling 0.1,
// dt 2e-7 s, skin 0.1 mm, no gravity. Two states:
//  - collisional (the default): the random sequential packing of make_packing, shrunk
//    affinely by 0.98 so that pairs overlap, with the input's pseudo-random velocities (Weyl
//    sequences of the sphere id, amplitude 0.05 m/s); it expands into a state of ~0.1
//    contacts per sphere;
//  - jammed (`--shrink 1 --v0 0` on a compress_packing output): at rest under its contact
//    network's stress.
//
// Run:   build/ci/tests/dem_bench PACKING.data [STEPS] [THREADS ...] [--shrink S] [--v0 V] [--lanes L]
// (--lanes: the touching pairs the contact law takes at once, DemSettings::contact_lanes)
// Prints, per thread count: steps, wall seconds, particle-steps per second and per core,
// neighbour-list builds, listed pairs and contacts per sphere, and a hash of the final state
// (equal hashes: a change to the force loop kept every bit).
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstdint>
#include <cstring>
#include <exception>
#include <string>
#include <vector>

#include "packing/lammps_data.hpp"
#include "suffusion/dem/system.hpp"

namespace {

using suffusion::dem::Grain;
using suffusion::dem::Particles;

struct Packing {
  Particles particles;
  Eigen::Vector3d box_m = Eigen::Vector3d::Zero();
};

// The packing shrunk affinely by `shrink`, with the velocities of the LIGGGHTS input:
// v0 (2 frac(id phi) - 1) per component, phi a different irrational per axis.
Packing read_packing(const std::string& file, double shrink, double v0_m_s) {
  const suffusion::bench::PackingFile data = suffusion::bench::read_packing_file(file);
  Packing packing;
  packing.box_m = data.box_m * shrink;
  for (const suffusion::bench::SphereRow& r : data.spheres) {
    const auto weyl = [&](double phi) {
      const double f = static_cast<double>(r.id) * phi;
      return v0_m_s * (2.0 * (f - std::floor(f)) - 1.0);
    };
    packing.particles.add(shrink * r.position_m, 0.5 * r.diameter_m, r.density_kg_m3,
                          r.type == 1 ? Grain::coarse : Grain::fine,
                          {weyl(0.6180339887498949), weyl(0.4142135623730950), weyl(0.7320508075688772)});
  }
  return packing;
}

// FNV-1a over the bits of every sphere's position, velocity and angular velocity, in id order.
std::uint64_t state_hash(const Particles& p) {
  std::vector<std::size_t> by_id(p.size());
  for (std::size_t i = 0; i < p.size(); ++i) by_id[p.id[i]] = i;
  std::uint64_t hash = 14695981039346656037ull;
  for (const std::size_t i : by_id) {
    for (const Eigen::Vector3d* v : {&p.position_m[i], &p.velocity_m_s[i], &p.angular_velocity_rad_s[i]}) {
      for (int a = 0; a < 3; ++a) {
        std::uint64_t bits;
        std::memcpy(&bits, &(*v)[a], sizeof bits);
        for (int byte = 0; byte < 8; ++byte) hash = (hash ^ ((bits >> (8 * byte)) & 0xff)) * 1099511628211ull;
      }
    }
  }
  return hash;
}

}  // namespace

int main(int argc, char** argv) try {
  double shrink = 0.98, v0_m_s = 0.05;
  int lanes = 0;
  std::vector<const char*> args;
  for (int a = 1; a < argc; ++a) {
    if (a + 1 < argc && std::strcmp(argv[a], "--shrink") == 0) {
      shrink = std::atof(argv[++a]);
    } else if (a + 1 < argc && std::strcmp(argv[a], "--v0") == 0) {
      v0_m_s = std::atof(argv[++a]);
    } else if (a + 1 < argc && std::strcmp(argv[a], "--lanes") == 0) {
      lanes = std::atoi(argv[++a]);
    } else {
      args.push_back(argv[a]);
    }
  }
  if (args.empty() || !(shrink > 0.0 && shrink <= 1.0) || !(v0_m_s >= 0.0)) {
    std::fprintf(stderr, "usage: dem_bench PACKING.data [STEPS] [THREADS ...] [--shrink S in (0, 1], 0.98] "
                         "[--v0 M_PER_S >= 0, 0.05] [--lanes 0|1|2|4, 0]\n");
    return 2;
  }
  const long steps = args.size() > 1 ? std::atol(args[1]) : 1000;
  std::vector<int> thread_counts;
  for (std::size_t a = 2; a < args.size(); ++a) thread_counts.push_back(std::atoi(args[a]));
  if (thread_counts.empty()) thread_counts = {1, 2};
  const Packing packing = read_packing(args[0], shrink, v0_m_s);
  suffusion::dem::Material material;  // E 1e8, nu 0.3, mu 0.5, e 0.3, mu_r 0.1
  std::printf("spheres %zu, box %.4g x %.4g x %.4g m, %ld steps\n", packing.particles.size(), packing.box_m.x(),
              packing.box_m.y(), packing.box_m.z(), steps);
  std::printf("threads  lanes  wall_s  particle_steps_per_s  per_core  list_builds  pairs_per_sphere  contacts_per_sphere  state_hash\n");
  for (int threads : thread_counts) {
    suffusion::dem::DemSettings settings;
    settings.time_step_s = 2e-7;
    settings.skin_m = 1e-4;
    settings.threads = threads;
    settings.contact_lanes = lanes;
    settings.periodic.upper_m = packing.box_m;
    settings.periodic.periodic = {true, true, true};
    suffusion::dem::DemSystem system(packing.particles, {}, material, material, settings);
    const auto start = std::chrono::steady_clock::now();
    system.run(steps);
    const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    const double rate = static_cast<double>(packing.particles.size()) * static_cast<double>(steps) / wall;
    const double spheres = static_cast<double>(packing.particles.size());
    std::printf("%7d  %5d  %6.2f  %20.4g  %8.4g  %11ld  %15.2f  %19.2f  %016llx\n", threads,
                system.contact_lanes(), wall, rate,
                rate / threads, system.neighbors().builds(),
                static_cast<double>(system.neighbors().pairs()) / spheres,
                2.0 * static_cast<double>(system.contacts()) / spheres,
                static_cast<unsigned long long>(state_hash(system.particles())));
  }
  return 0;
} catch (const std::exception& e) {
  std::fprintf(stderr, "dem_bench: %s\n", e.what());
  return 1;
}
