#include "suffusion/dem/system.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>

#include "contact_kinematics.hpp"

#ifdef _OPENMP
#include <omp.h>
#endif

namespace suffusion::dem {

namespace {

// Elastic energy of a normal Hertz contact: the integral of 4/3 E* sqrt(R*) delta^(3/2).
double hertz_energy(const MaterialPair& m, double effective_radius, double overlap) {
  return 8.0 / 15.0 * m.effective_modulus_Pa * std::sqrt(effective_radius) * std::pow(overlap, 2.5);
}

std::string text(double x) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.3g", x);
  return buffer;
}

int thread_id() {
#ifdef _OPENMP
  return omp_get_thread_num();
#else
  return 0;
#endif
}

// The settings with the default skin filled in: a tenth of the smallest radius.
DemSettings with_default_skin(DemSettings settings, const Particles& particles) {
  if (settings.skin_m <= 0.0 && particles.size() > 0) {
    settings.skin_m = 0.1 * *std::min_element(particles.radius_m.begin(), particles.radius_m.end());
  }
  return settings;
}

}  // namespace

double DemSystem::stable_time_step_s(const Particles& p, const Material& m, double fraction) {
  double limit = std::numeric_limits<double>::infinity();
  constexpr double pi = 3.141592653589793238462643383279502884;
  for (std::size_t i = 0; i < p.size(); ++i) {
    const double r = p.radius_m[i];
    const double density = p.mass_kg[i] / (4.0 / 3.0 * pi * r * r * r);
    limit = std::min(limit, fraction * rayleigh_time_step_s(m, r, density));
  }
  return limit;
}

DemSystem::DemSystem(Particles particles, std::vector<PlaneWall> walls, const Material& particle_material,
                     const Material& wall_material, const DemSettings& settings)
    : particles_(std::move(particles)),
      walls_(std::move(walls)),
      sphere_pair_(material_pair(particle_material, particle_material)),
      wall_pair_(material_pair(particle_material, wall_material)),
      settings_(with_default_skin(settings, particles_)),
      neighbors_(settings_.skin_m, settings_.periodic) {
  if (particles_.size() == 0) throw std::invalid_argument("DEM system: no spheres");
  if (!(settings_.time_step_s > 0.0)) throw std::invalid_argument("DEM system: time step must be > 0 s");
  if (!(settings_.threads >= 1)) throw std::invalid_argument("DEM system: threads must be >= 1");
  const double stable = stable_time_step_s(particles_, particle_material, settings_.rayleigh_fraction);
  if (settings_.time_step_s > stable && !settings_.allow_unstable_time_step) {
    throw UnstableTimeStep("DEM time step " + text(settings_.time_step_s) + " s is above the stability limit " +
                           text(stable) + " s (" + text(settings_.rayleigh_fraction) +
                           " of the smallest sphere's Rayleigh time step); accepted: dt <= " + text(stable) +
                           " s");
  }
  wall_history_.assign(walls_.size(), std::vector<ContactHistory>(particles_.size()));
  thread_force_.assign(static_cast<std::size_t>(settings_.threads), {});
  thread_torque_.assign(static_cast<std::size_t>(settings_.threads), {});
  thread_force_sum_.assign(static_cast<std::size_t>(settings_.threads), 0.0);
  neighbors_.build(particles_, settings_.threads);
  compute_forces(0.0);  // the setup evaluation advances no history (as LIGGGHTS' setup)
  if (settings_.allow_unstable_time_step) watched_energy_J_ = energy().total();
}

void DemSystem::compute_forces(double history_dt) {
  Particles& p = particles_;
  const std::size_t n = p.size();
  const double dt = history_dt;
  const int threads = settings_.threads;
  std::size_t touching = 0;
#pragma omp parallel num_threads(threads) reduction(+ : touching)
  {
    const auto t = static_cast<std::size_t>(thread_id());
    std::vector<Eigen::Vector3d>& force = thread_force_[t];
    std::vector<Eigen::Vector3d>& torque = thread_torque_[t];
    force.assign(n, Eigen::Vector3d::Zero());
    torque.assign(n, Eigen::Vector3d::Zero());
    double force_sum = 0.0;
    // Interleaved chunks: the coarse owners' long rows spread over the threads.
#pragma omp for schedule(static, 64)
    for (std::size_t i = 0; i < n; ++i) {
      for (std::size_t k = neighbors_.begin(i); k < neighbors_.end(i); ++k) {
        const std::size_t j = neighbors_.partner(k);
        const Eigen::Vector3d d = settings_.periodic.any()
                                      ? settings_.periodic.separation(p.position_m[i], p.position_m[j])
                                      : Eigen::Vector3d(p.position_m[i] - p.position_m[j]);
        const double touch = p.radius_m[i] + p.radius_m[j];
        const double squared = d.squaredNorm();
        ContactHistory& history = neighbors_.history(k);
        if (squared >= touch * touch) {
          history = ContactHistory{};
          continue;
        }
        const double distance = std::sqrt(squared);
        const double overlap = touch - distance;
        ++touching;
        const Eigen::Vector3d normal = d / distance;
        const PairConstants pair =
            pair_constants(sphere_pair_, p.radius_m[i], p.mass_kg[i], p.radius_m[j], p.mass_kg[j]);
        const ContactForce f = hertz_mindlin(pair, detail::kinematics(p, i, j, normal, overlap), dt, history);
        const Eigen::Vector3d shear_torque = normal.cross(f.tangential_force_N);
        force_sum += f.force_N.norm();
        force[i] += f.force_N;
        force[j] -= f.force_N;
        torque[i] += -(p.radius_m[i] - 0.5 * overlap) * shear_torque + f.rolling_torque_Nm;
        torque[j] += -(p.radius_m[j] - 0.5 * overlap) * shear_torque - f.rolling_torque_Nm;
      }
    }
    thread_force_sum_[t] = force_sum;
    // Sum the threads' buffers in thread order (deterministic), spheres split among threads.
#pragma omp for schedule(static)
    for (std::size_t i = 0; i < n; ++i) {
      Eigen::Vector3d f = p.mass_kg[i] * settings_.gravity_m_s2;
      Eigen::Vector3d m = Eigen::Vector3d::Zero();
      for (int b = 0; b < threads; ++b) {
        f += thread_force_[static_cast<std::size_t>(b)][i];
        m += thread_torque_[static_cast<std::size_t>(b)][i];
      }
      p.force_N[i] = f;
      p.torque_Nm[i] = m;
    }
  }
  contacts_ = touching;
  // In thread order (deterministic; a reduction clause combines in arrival order).
  contact_force_sum_N_ = 0.0;
  for (const double sum : thread_force_sum_) contact_force_sum_N_ += sum;

  // Sphere-wall contacts: the wall is a body of infinite radius and mass moving with its
  // velocity and not turning.
  for (std::size_t w = 0; w < walls_.size(); ++w) {
    PlaneWall& wall = walls_[w];
    wall.force_on_wall_N.setZero();
    wall.contact_stiffness_N_m = 0.0;
    wall.elastic_normal_force_N = 0.0;
    for (std::size_t i = 0; i < n; ++i) {
      ContactHistory& history = wall_history_[w][i];
      // The contact: with the plane, or with the sieve's solid part nearest the centre.
      const std::optional<detail::WallTouch> touch = detail::wall_touch(wall, p, i);
      if (!touch) {
        history = ContactHistory{};
        continue;
      }
      const PairConstants pair = pair_constants(wall_pair_, p.radius_m[i], p.mass_kg[i], infinite, infinite);
      const ContactForce f = hertz_mindlin(pair, detail::wall_kinematics(wall, p, i, *touch), dt, history);
      p.force_N[i] += f.force_N;
      p.torque_Nm[i] += -touch->arm_m * touch->normal.cross(f.tangential_force_N) + f.rolling_torque_Nm;
      wall.force_on_wall_N -= f.force_N;
      const double sqrt_r_delta = std::sqrt(pair.effective_radius_m * touch->overlap_m);
      wall.contact_stiffness_N_m += 2.0 * pair.effective_modulus_Pa * sqrt_r_delta;
      wall.elastic_normal_force_N += 4.0 / 3.0 * pair.effective_modulus_Pa * sqrt_r_delta * touch->overlap_m;
    }
    wall.normal_force_N = -wall.force_on_wall_N.dot(wall.normal);
  }
}

void DemSystem::move_walls(double dt) {
  for (PlaneWall& wall : walls_) {
    if (wall.servo) {
      const StressServo& s = *wall.servo;
      const double stress = wall.elastic_normal_force_N / s.area_m2;
      const double speed = std::clamp(s.gain_m_per_s_Pa * (s.target_stress_Pa - stress), -s.max_speed_m_s,
                                      s.max_speed_m_s);
      wall.velocity_m_s = speed * wall.normal;  // below target: into the domain
    }
    wall.point_m += dt * wall.velocity_m_s;
  }
}

void DemSystem::step() {
  Particles& p = particles_;
  const double dt = settings_.time_step_s;
  const std::size_t n = p.size();
  double largest_step = 0.0;  // squared
  const bool periodic = settings_.periodic.any();
#pragma omp parallel for num_threads(settings_.threads) schedule(static) reduction(max : largest_step)
  for (std::size_t i = 0; i < n; ++i) {
    p.velocity_m_s[i] += 0.5 * dt / p.mass_kg[i] * p.force_N[i];
    p.angular_velocity_rad_s[i] += 0.5 * dt / p.inertia_kg_m2[i] * p.torque_Nm[i];
    largest_step = std::max(largest_step, p.velocity_m_s[i].squaredNorm());
    p.position_m[i] += dt * p.velocity_m_s[i];
    if (periodic) settings_.periodic.wrap(p.position_m[i]);
  }
  move_walls(dt);
  neighbors_.moved(largest_step * dt * dt);
  if (neighbors_.due()) neighbors_.build(p, settings_.threads);
  compute_forces(dt);
#pragma omp parallel for num_threads(settings_.threads) schedule(static)
  for (std::size_t i = 0; i < n; ++i) {
    p.velocity_m_s[i] += 0.5 * dt / p.mass_kg[i] * p.force_N[i];
    p.angular_velocity_rad_s[i] += 0.5 * dt / p.inertia_kg_m2[i] * p.torque_Nm[i];
  }
  time_s_ += dt;
  ++steps_;
  remove_passed_grains();
  if (watched_energy_J_ >= 0.0 && steps_ % 100 == 0) {
    const bool walls_still = std::all_of(walls_.begin(), walls_.end(), [](const PlaneWall& w) {
      return !w.servo && w.velocity_m_s.isZero();
    });
    const double now = energy().total();
    if (walls_still && now > 2.0 * std::fabs(watched_energy_J_) + 1e-12) {
      throw UnstableTimeStep("DEM run stopped at step " + std::to_string(steps_) + ": its energy grew from " +
                             text(watched_energy_J_) + " J to " + text(now) +
                             " J with nothing feeding it; the time step " + text(dt) + " s is too large");
    }
  }
}

void DemSystem::remove_passed_grains() {
  Particles& p = particles_;
  std::vector<bool> gone(p.size(), false);
  bool any = false;
  for (std::size_t w = 0; w < walls_.size(); ++w) {
    if (!walls_[w].sieve) continue;
    for (std::size_t i = 0; i < p.size(); ++i) {
      if (!gone[i] && walls_[w].distance(p.position_m[i]) < -p.radius_m[i]) {
        gone[i] = true;
        any = true;
        passed_.push_back({time_s_, w, p.mass_kg[i], p.radius_m[i], static_cast<int>(p.grain[i])});
      }
    }
  }
  if (!any) return;
  // Compact the arrays; the new index of each kept sphere maps the histories over.
  std::vector<std::size_t> new_index(p.size(), NeighborList::removed_sphere);
  std::size_t kept = 0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    if (gone[i]) continue;
    new_index[i] = kept;
    p.position_m[kept] = p.position_m[i];
    p.velocity_m_s[kept] = p.velocity_m_s[i];
    p.angular_velocity_rad_s[kept] = p.angular_velocity_rad_s[i];
    p.force_N[kept] = p.force_N[i];
    p.torque_Nm[kept] = p.torque_Nm[i];
    p.radius_m[kept] = p.radius_m[i];
    p.mass_kg[kept] = p.mass_kg[i];
    p.inertia_kg_m2[kept] = p.inertia_kg_m2[i];
    p.grain[kept] = p.grain[i];
    for (auto& history : wall_history_) history[kept] = history[i];
    ++kept;
  }
  for (auto* array : {&p.position_m, &p.velocity_m_s, &p.angular_velocity_rad_s, &p.force_N, &p.torque_Nm}) {
    array->resize(kept);
  }
  p.radius_m.resize(kept);
  p.mass_kg.resize(kept);
  p.inertia_kg_m2.resize(kept);
  p.grain.resize(kept);
  for (auto& history : wall_history_) history.resize(kept);
  neighbors_.renumber(new_index, kept);
  neighbors_.build(p, settings_.threads);
}

void DemSystem::run(long steps) {
  for (long s = 0; s < steps; ++s) step();
}

EnergyBudget DemSystem::energy() const {
  const Particles& p = particles_;
  EnergyBudget e;
  for (std::size_t i = 0; i < p.size(); ++i) {
    e.kinetic_J += 0.5 * p.mass_kg[i] * p.velocity_m_s[i].squaredNorm() +
                   0.5 * p.inertia_kg_m2[i] * p.angular_velocity_rad_s[i].squaredNorm();
    e.potential_J -= p.mass_kg[i] * settings_.gravity_m_s2.dot(p.position_m[i]);
    for (std::size_t k = neighbors_.begin(i); k < neighbors_.end(i); ++k) {
      const std::size_t j = neighbors_.partner(k);
      const double overlap =
          p.radius_m[i] + p.radius_m[j] - settings_.periodic.separation(p.position_m[i], p.position_m[j]).norm();
      if (overlap > 0.0) {
        const double r = p.radius_m[i] * p.radius_m[j] / (p.radius_m[i] + p.radius_m[j]);
        e.elastic_J += hertz_energy(sphere_pair_, r, overlap);
      }
    }
    for (const PlaneWall& wall : walls_) {
      const double overlap = p.radius_m[i] - (p.position_m[i] - wall.nearest_solid_point(p.position_m[i])).norm();
      if (overlap > 0.0 && (wall.sieve || wall.distance(p.position_m[i]) > 0.0)) {
        e.elastic_J += hertz_energy(wall_pair_, p.radius_m[i], overlap);
      }
    }
  }
  return e;
}

}  // namespace suffusion::dem
