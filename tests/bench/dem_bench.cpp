// DEM throughput on a dense gap-graded packing, the same case as the LIGGGHTS baseline
// (tests/bench/liggghts/in.gapgraded): the periodic packing of tests/bench/packing/
// make_packing, shrunk affinely by 0.98 so that pairs overlap, the same pseudo-random
// velocities (Weyl sequences of the sphere id, amplitude 0.05 m/s), E 1e8 Pa, nu 0.3, mu 0.5,
// e 0.3, rolling 0.1, dt 2e-7 s, skin 0.1 mm, no gravity.
//
// Run:   build/release/tests/dem_bench PACKING.data [STEPS] [THREADS ...]
// Prints, per thread count: steps, wall seconds, particle-steps per second and per core,
// neighbour-list builds, listed pairs and contacts per sphere.
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "suffusion/dem/system.hpp"

namespace {

using suffusion::dem::Grain;
using suffusion::dem::Particles;

struct Packing {
  Particles particles;
  double box_m = 0.0;
};

// LAMMPS data file, atom_style sphere: `id type diameter density x y z` under "Atoms", a cube
// from 0 to xhi.
Packing read_packing(const std::string& file, double shrink) {
  std::ifstream in(file);
  if (!in) throw std::runtime_error("dem_bench: cannot open " + file);
  Packing packing;
  std::string line;
  std::size_t atoms = 0;
  while (std::getline(in, line)) {
    std::istringstream words(line);
    double lo = 0.0, hi = 0.0;
    std::string a, b;
    if (line.find("atoms") != std::string::npos) atoms = std::stoul(line);
    if (line.find("xlo xhi") != std::string::npos && (words >> lo >> hi)) packing.box_m = hi * shrink;
    if (line.rfind("Atoms", 0) == 0) break;
  }
  struct Row {
    long id;
    int type;
    double diameter, density, x, y, z;
  };
  std::vector<Row> rows;
  while (rows.size() < atoms && std::getline(in, line)) {
    std::istringstream words(line);
    Row r{};
    if (words >> r.id >> r.type >> r.diameter >> r.density >> r.x >> r.y >> r.z) rows.push_back(r);
  }
  if (rows.size() != atoms || packing.box_m <= 0.0) throw std::runtime_error("dem_bench: bad data file " + file);
  for (const Row& r : rows) {
    // The velocities of the LIGGGHTS input: v0 (2 frac(id phi) - 1) per component.
    const auto weyl = [&](double phi) {
      const double f = static_cast<double>(r.id) * phi;
      return 0.05 * (2.0 * (f - std::floor(f)) - 1.0);
    };
    packing.particles.add({r.x * shrink, r.y * shrink, r.z * shrink}, 0.5 * r.diameter, r.density,
                          r.type == 1 ? Grain::coarse : Grain::fine,
                          {weyl(0.6180339887498949), weyl(0.4142135623730950), weyl(0.7320508075688772)});
  }
  return packing;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 2) {
    std::fprintf(stderr, "usage: dem_bench PACKING.data [STEPS] [THREADS ...]\n");
    return 2;
  }
  const long steps = argc > 2 ? std::atol(argv[2]) : 1000;
  std::vector<int> thread_counts;
  for (int a = 3; a < argc; ++a) thread_counts.push_back(std::atoi(argv[a]));
  if (thread_counts.empty()) thread_counts = {1, 2};
  const Packing packing = read_packing(argv[1], 0.98);
  suffusion::dem::Material material;  // E 1e8, nu 0.3, mu 0.5, e 0.3, mu_r 0.1
  std::printf("spheres %zu, box %.4g m, %ld steps\n", packing.particles.size(), packing.box_m, steps);
  std::printf("threads  wall_s  particle_steps_per_s  per_core  list_builds  pairs_per_sphere  contacts_per_sphere\n");
  for (int threads : thread_counts) {
    suffusion::dem::DemSettings settings;
    settings.time_step_s = 2e-7;
    settings.skin_m = 1e-4;
    settings.threads = threads;
    settings.periodic.upper_m = Eigen::Vector3d::Constant(packing.box_m);
    settings.periodic.periodic = {true, true, true};
    suffusion::dem::DemSystem system(packing.particles, {}, material, material, settings);
    const auto start = std::chrono::steady_clock::now();
    system.run(steps);
    const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    const double rate = static_cast<double>(packing.particles.size()) * static_cast<double>(steps) / wall;
    const double spheres = static_cast<double>(packing.particles.size());
    std::printf("%7d  %6.2f  %20.4g  %8.4g  %11ld  %15.2f  %19.2f\n", threads, wall, rate, rate / threads,
                system.neighbors().builds(), static_cast<double>(system.neighbors().pairs()) / spheres,
                2.0 * static_cast<double>(system.contacts()) / spheres);
  }
  return 0;
}
