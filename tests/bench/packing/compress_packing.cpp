// compress_packing: the jammed version of a make_packing packing, for the dense DEM throughput
// benchmark (tests/bench/liggghts/README.md). A random sequential packing has no contact
// network (its spheres fly apart into the gaps once the box is shrunk a little); this tool
// shrinks the periodic cube affinely (DemSystem::scale_periodic_cell), a small strain at a
// time, and lets our DEM engine relax the spheres between (velocities zeroed after each
// relaxation: a quench), until the mean stress of the contacts holds at the target. The
// result carries a load on a network of contacts, as a sample does after preparation
// (thesis §3.2.2).
//
// Usage:  build/ci/tests/compress_packing IN.data OUT.data [TARGET_kPa=50] [THREADS=2]
// Material and time step of the benchmark but without friction (below): E 1e8 Pa, nu 0.3,
// e 0.3, dt 2e-7 s, skin 0.1 mm, no gravity. Prints every tenth relaxation and the last ones.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <string>

#include "packing/lammps_data.hpp"
#include "suffusion/dem/analysis.hpp"
#include "suffusion/dem/system.hpp"

namespace {

using suffusion::bench::PackingFile;
using suffusion::dem::Particles;

constexpr long steps_per_relaxation = 500;  // about 25 collision times of two fines
constexpr double max_strain = 1e-3;         // per relaxation, below half the target stress
constexpr double tolerance = 0.05;          // relative, on the mean stress
constexpr int settled_relaxations = 3;      // in a row within the tolerance
constexpr int max_relaxations = 3000;

Particles spheres_of(const PackingFile& packing) {
  Particles p;
  for (const auto& row : packing.spheres) {
    p.add(row.position_m, 0.5 * row.diameter_m, row.density_kg_m3,
          row.type == 1 ? suffusion::dem::Grain::coarse : suffusion::dem::Grain::fine);
  }
  return p;
}

suffusion::dem::DemSystem periodic_system(const Particles& particles, const Eigen::Vector3d& box_m, int threads) {
  suffusion::dem::DemSettings settings;
  settings.time_step_s = 2e-7;
  settings.skin_m = 1e-4;
  settings.threads = threads;
  settings.periodic.upper_m = box_m;
  settings.periodic.periodic = {true, true, true};
  // Frictionless: the packing's equilibrium then needs no tangential force, so it is still an
  // equilibrium when the benchmark loads it with friction and empty contact histories (a
  // frictional packing, reloaded without its histories, slips and loses its contacts).
  suffusion::dem::Material material;  // E 1e8, nu 0.3, e 0.3
  material.friction = 0.0;
  material.rolling_friction = 0.0;
  return suffusion::dem::DemSystem(particles, {}, material, material, settings);
}

double solid_fraction(const Particles& p, const Eigen::Vector3d& box_m) {
  double volume = 0.0;
  for (double r : p.radius_m) volume += 4.0 / 3.0 * 3.141592653589793 * r * r * r;
  return volume / box_m.prod();
}

}  // namespace

int main(int argc, char** argv) try {
  if (argc < 3) {
    std::fprintf(stderr, "usage: compress_packing IN.data OUT.data [TARGET_kPa=50] [THREADS=2]\n");
    return 2;
  }
  const double target_Pa = 1e3 * (argc > 3 ? std::atof(argv[3]) : 50.0);
  const int threads = argc > 4 ? std::atoi(argv[4]) : 2;
  if (!(target_Pa > 0.0) || threads < 1) {
    std::fprintf(stderr, "compress_packing: TARGET_kPa must be > 0 and THREADS >= 1\n");
    return 2;
  }
  PackingFile packing = suffusion::bench::read_packing_file(argv[1]);
  suffusion::dem::DemSystem system = periodic_system(spheres_of(packing), packing.box_m, threads);
  std::printf("relaxation  box_mm  solid_fraction  mean_stress_kPa  coordination\n");
  int settled = 0;
  for (int k = 1; settled < settled_relaxations; ++k) {
    if (k > max_relaxations) {
      std::fprintf(stderr, "compress_packing: the stress did not settle at %g kPa in %d relaxations\n",
                   1e-3 * target_Pa, max_relaxations);
      return 1;
    }
    system.run(steps_per_relaxation);
    Particles& p = system.particles();
    for (std::size_t i = 0; i < p.size(); ++i) {
      p.velocity_m_s[i].setZero();
      p.angular_velocity_rad_s[i].setZero();
    }
    const Eigen::Vector3d box_m = system.box().upper_m;
    const suffusion::dem::ContactList contacts = system.contact_list();
    const double stress_Pa = suffusion::dem::contact_stress_Pa(contacts, box_m.prod()).trace() / 3.0;
    const double error = stress_Pa / target_Pa - 1.0;
    settled = std::fabs(error) < tolerance ? settled + 1 : 0;
    if (k % 10 == 0 || settled > 0) {
      std::printf("%10d  %6.4f  %14.4f  %15.2f  %12.2f\n", k, 1e3 * box_m.x(), solid_fraction(p, box_m),
                  1e-3 * stress_Pa, 2.0 * static_cast<double>(contacts.spheres.size()) / static_cast<double>(p.size()));
      std::fflush(stdout);
    }
    if (settled == settled_relaxations) break;
    // Shrink at the largest strain below half the target, then by a strain that follows the
    // error (a 1 % higher stress for a strain of about 1e-4 near the target: no overshoot).
    const double strain = max_strain * std::clamp(-2.0 * error, -1.0, 1.0);
    system.scale_periodic_cell(1.0 - strain);
  }
  const Particles& particles = system.particles();
  packing.box_m = system.box().upper_m;
  for (std::size_t k = 0; k < particles.size(); ++k) packing.spheres[particles.id[k]].position_m = particles.position_m[k];
  char title[160];
  std::snprintf(title, sizeof title, "jammed gap-graded packing, mean stress %.1f kPa (compress_packing %s)",
                1e-3 * target_Pa, argv[1]);
  suffusion::bench::write_packing_file(argv[2], packing, title);
  std::printf("wrote %s: %zu spheres, box x %.6f mm\n", argv[2], particles.size(), 1e3 * packing.box_m.x());
  return 0;
} catch (const std::exception& e) {
  std::fprintf(stderr, "compress_packing: %s\n", e.what());
  return 1;
}
