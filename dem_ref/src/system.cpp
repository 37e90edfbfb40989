#include "suffusion/dem/system.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <limits>
#include <numbers>
#include <optional>
#include <string>

#include "contact_kinematics.hpp"
#include "write_prefetch.hpp"

#ifdef _OPENMP
#include <omp.h>
#endif

namespace suffusion::dem {

namespace {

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

int thread_count() {
#ifdef _OPENMP
  return omp_get_num_threads();
#else
  return 1;
#endif
}

double wall_time_s() {
#ifdef _OPENMP
  return omp_get_wtime();
#else
  return 0.0;
#endif
}

// Half a kick of velocity Verlet.
inline void kick(Particles& p, std::size_t i, double dt) {
  p.velocity_m_s[i] += 0.5 * dt / p.mass_kg[i] * p.force_N[i];
  p.angular_velocity_rad_s[i] += 0.5 * dt / p.inertia_kg_m2[i] * p.torque_Nm[i];
}

// x_i - x_j to the nearest image, as PeriodicBox::separation, with the box's axes resolved once
// for the force loop: half = infinity on an open axis.
struct NearestImage {
  Eigen::Array3d length, half;
  explicit NearestImage(const PeriodicBox& box) {
    for (int a = 0; a < 3; ++a) {
      length[a] = box.periodic[a] ? box.upper_m[a] - box.lower_m[a] : 0.0;
      half[a] = box.periodic[a] ? 0.5 * length[a] : std::numeric_limits<double>::infinity();
    }
  }
  // A select per axis, no casts: the force loop takes it for every listed pair.
  [[gnu::always_inline]] Eigen::Vector3d operator()(const Eigen::Vector3d& xi, const Eigen::Vector3d& xj) const {
    const Eigen::Array3d d = (xi - xj).array();
    return (d > half).select(d - length, (d < -half).select(d + length, d)).matrix();
  }
};

// The settings with the default skin filled in: a tenth of the smallest radius.
DemSettings with_default_skin(DemSettings settings, const Particles& particles) {
  if (settings.skin_m <= 0.0 && particles.size() > 0) {
    settings.skin_m = 0.1 * *std::min_element(particles.radius_m.begin(), particles.radius_m.end());
  }
  return settings;
}

// A pair is the nearest images of its spheres: every periodic length must exceed twice the
// reach of the largest pair, or a sphere would touch two images of another.
void check_periodic_cell(const PeriodicBox& box, const Particles& p, double skin_m) {
  const double reach_m = 2.0 * *std::max_element(p.radius_m.begin(), p.radius_m.end()) + skin_m;
  for (int a = 0; a < 3; ++a) {
    const double length = box.upper_m[a] - box.lower_m[a];
    if (box.periodic[a] && !(length > 2.0 * reach_m)) {
      throw std::invalid_argument("DEM system: the periodic length along axis " + std::to_string(a) + ", " +
                                  text(length) + " m, must exceed twice the largest diameter plus the skin, " +
                                  text(2.0 * reach_m) + " m");
    }
  }
}

// The lanes asked for, or the most this processor runs; refused: a width it cannot run.
int resolved_lanes(int asked) {
#if defined(__x86_64__)
  const int widest = __builtin_cpu_supports("avx2") ? 4 : 2;
#else
  const int widest = 2;
#endif
  if (asked == 0) return widest;
  if (asked != 1 && asked != 2 && asked != 4) {
    throw std::invalid_argument("DEM system: contact lanes " + std::to_string(asked) +
                                "; accepted: 0 (the most this processor runs), 1, 2, 4");
  }
  if (asked > widest) {
    throw std::invalid_argument("DEM system: contact lanes 4 need AVX2, which this processor lacks; accepted: 0, 1, 2");
  }
  return asked;
}

}  // namespace

double DemSystem::stable_time_step_s(const Particles& p, const Material& m, double fraction) {
  double limit = std::numeric_limits<double>::infinity();
  using std::numbers::pi;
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
      lanes_(resolved_lanes(settings.contact_lanes)),
      write_prefetch_(settings_.threads > 1 && detail::processor_prefetches_for_write()),
      neighbors_(settings_.skin_m, settings_.periodic) {
  if (particles_.size() == 0) throw std::invalid_argument("DEM system: no spheres");
  if (!(settings_.time_step_s > 0.0)) throw std::invalid_argument("DEM system: time step must be > 0 s");
  if (!(settings_.threads >= 1)) throw std::invalid_argument("DEM system: threads must be >= 1");
  check_periodic_cell(settings_.periodic, particles_, settings_.skin_m);
  const double stable = stable_time_step_s(particles_, particle_material, settings_.rayleigh_fraction);
  if (settings_.time_step_s > stable && !settings_.allow_unstable_time_step) {
    throw UnstableTimeStep("DEM time step " + text(settings_.time_step_s) + " s is above the stability limit " +
                           text(stable) + " s (" + text(settings_.rayleigh_fraction) +
                           " of the smallest sphere's Rayleigh time step); accepted: dt <= " + text(stable) +
                           " s");
  }
  wall_history_.assign(walls_.size(), std::vector<ContactHistory>(particles_.size()));
  if (settings_.rebalance_every_steps < 0) {
    throw std::invalid_argument("DEM system: rebalance_every_steps " + std::to_string(settings_.rebalance_every_steps) +
                                "; accepted: 0 (never) or a count of steps >= 1");
  }
  part_forces_.resize(static_cast<std::size_t>(settings_.threads));
  partition_ = ThreadPartition(settings_.threads);
  rebuild_neighbors();
  compute_forces(0.0, 0.0);  // the setup evaluation advances no history (as LIGGGHTS' setup)
  if (settings_.allow_unstable_time_step) watched_energy_J_ = energy().total();
}

// The sum of a sphere's forces is in pair order (the pairs' order in the list, by owner), the
// same for any thread count: gravity and the external force, then each touching pair's
// force, then its walls'. A part evaluates its pairs in that order and adds each force on one
// of its spheres at once; a force on another part's sphere it keeps (crossing), to be added by
// that part after the pass. A sphere that a lower part's pair touches is late: those forces
// come first in pair order, so its own part keeps its forces too and adds them after the lower
// parts' crossing ones, and before the higher parts'. With one thread nothing is kept.
void DemSystem::compute_forces(double history_dt, double kick_dt) {
  const int parts = settings_.threads;
#pragma omp parallel num_threads(parts)
  {
    // Fewer threads than asked (a nested region): each takes several parts.
    const int t = thread_id(), threads = thread_count();
    // Each part's busy time, which the next cut follows (rebalance_parts).
    const auto timed = [&](int part, const auto& work) {
      const double start_s = wall_time_s();
      work();
      part_forces_[static_cast<std::size_t>(part)].busy_s += wall_time_s() - start_s;
    };
    for (int part = t; part < parts; part += threads) timed(part, [&] { force_pass(part, history_dt); });
#pragma omp barrier
    for (int part = t; part < parts; part += threads) timed(part, [&] { add_kept_forces(part, kick_dt); });
  }
  total_contacts();
}

// After every change of the list, and at each rebalancing: the busy times and the owners'
// force sums start anew with the cut.
void DemSystem::split_parts() {
  partition_.split(neighbors_, particles_.size());
  for (PartForces& part : part_forces_) part.busy_s = 0.0;
  steps_since_cut_ = 0;
  owner_force_sum_N_.assign(particles_.size(), 0.0);
}

void DemSystem::rebalance_parts() {
  std::vector<double> busy_s;
  for (const PartForces& part : part_forces_) busy_s.push_back(part.busy_s);
  if (partition_.rebalance(busy_s)) split_parts();
}

// The sphere pairs of owners [first, last), the touching ones W at a time (W = 1: one at a
// time on double).
template <int W>
[[gnu::always_inline]] inline void DemSystem::sphere_pairs(std::size_t first, std::size_t last, double dt,
                                                           PartForces& kept) {
  Particles& p = particles_;
  std::vector<SphereForce>& crossing = kept.crossing;
  std::vector<SphereForce>& late = kept.late;
  const NearestImage separation(settings_.periodic);
  // The distance check of every listed pair is the hot loop: one flat loop over the pairs
  // (rows of fines are short, and a loop per row would mispredict at each), its arrays held
  // in locals, which the byte stores into `touched` cannot alias.
  const Eigen::Vector3d* const position = p.position_m.data();
  const double* const radius = p.radius_m.data();
  const Eigen::Vector3d* const velocity = p.velocity_m_s.data();
  const Eigen::Vector3d* const spin = p.angular_velocity_rad_s.data();
  Eigen::Vector3d* const force = p.force_N.data();
  Eigen::Vector3d* const torque = p.torque_Nm.data();
  const std::uint8_t* const is_late = partition_.late();
  const std::size_t* const owner = neighbors_.owner_data();
  const std::size_t* const partner = neighbors_.partner_data();
  std::uint8_t* const touched_flag = neighbors_.touched_data();
  std::size_t contacts = 0;
  double* const owner_force_sum = owner_force_sum_N_.data();
  std::fill(owner_force_sum + first, owner_force_sum + last, 0.0);
  // A touching pair's force and torques added to its spheres, or kept (compute_forces); i is
  // this part's, j may be another's.
  const auto add = [&](std::size_t i, std::size_t j, const Eigen::Vector3d& force_N, const Eigen::Vector3d& torque_i,
                       const Eigen::Vector3d& torque_j) __attribute__((always_inline)) {
    ++contacts;
    owner_force_sum[i] += force_N.norm();
    if (!is_late[i]) {
      force[i] += force_N;
      torque[i] += torque_i;
    } else {
      late.push_back({i, force_N, torque_i});
    }
    const bool own = j >= first && j < last;
    if (own && !is_late[j]) {
      force[j] -= force_N;  // the same bits as adding -F
      torque[j] += torque_j;
    } else {
      if (!own && write_prefetch_ && crossing.size() + 8 < crossing.capacity()) {
        detail::prefetch_for_write(crossing.data() + crossing.size() + 8);
      }
      (own ? late : crossing).push_back({j, -force_N, torque_j});
    }
  };
  // Touching pairs wait in groups of W, and the law runs on them at once (W lanes, lanes.hpp);
  // their forces are then added in pair order, with the bits one at a time would give.
  std::size_t waiting = 0;
  std::size_t pair_k[W], pair_i[W], pair_j[W];
  Eigen::Vector3d pair_d[W];
  double pair_squared[W];
  // The law on double for waiting pair l.
  const auto one_at_a_time = [&](std::size_t l) {
    ContactHistory& stored = neighbors_.history(pair_k[l]);
    LawHistory<double> history{vec3(stored.tangential_displacement_m), vec3(stored.rolling_torque_Nm)};
    const detail::PairContact<double> c = detail::sphere_pair_contact(
        sphere_pair_, detail::pair_input(p, pair_i[l], pair_j[l], pair_d[l], pair_squared[l]), dt, history);
    stored = {eigen(history.tangential_displacement_m), eigen(history.rolling_torque_Nm)};
    add(pair_i[l], pair_j[l], eigen(c.law.force_N), eigen(c.torque_i_Nm), eigen(c.torque_j_Nm));
  };
  const std::size_t pairs_end = neighbors_.begin(last);
  for (std::size_t k = neighbors_.begin(first); k < pairs_end; ++k) {
    const std::size_t i = owner[k];
    const std::size_t j = partner[k];
    // The partners are scattered in memory (a coarse grain's reach many cells): fetch ahead.
    if (k + 16 < pairs_end) {
      const std::size_t ahead = partner[k + 16];
      __builtin_prefetch(&position[ahead]);
      __builtin_prefetch(&radius[ahead]);
      if (ahead >= first && ahead < last) {
        __builtin_prefetch(&force[ahead], 1);
        __builtin_prefetch(&torque[ahead], 1);
      } else {  // another part's: its thread is writing its forces, and wrote its velocities
        __builtin_prefetch(&velocity[ahead]);
        __builtin_prefetch(&spin[ahead]);
      }
    }
    const Eigen::Vector3d d = separation(position[i], position[j]);
    const double touch = radius[i] + radius[j];
    const double squared = d.squaredNorm();
    std::uint8_t& touched = touched_flag[k];
    if (squared >= touch * touch) {
      if (touched) neighbors_.history(k) = ContactHistory{};
      touched = 0;
      continue;
    }
    touched = 1;
    pair_k[waiting] = k;
    pair_i[waiting] = i;
    pair_j[waiting] = j;
    pair_d[waiting] = d;
    pair_squared[waiting] = squared;
    if (++waiting < W) continue;
    waiting = 0;
    if constexpr (W == 1) {
      one_at_a_time(0);
    } else {
      const auto stored = [&](int l) -> ContactHistory& { return neighbors_.history(pair_k[l]); };
      LawHistory<Lanes<W>> history{
          lanes_of<W>([&](int l) -> const Eigen::Vector3d& { return stored(l).tangential_displacement_m; }),
          lanes_of<W>([&](int l) -> const Eigen::Vector3d& { return stored(l).rolling_torque_Nm; })};
      const detail::PairContact<Lanes<W>> c = detail::sphere_pair_contact(
          sphere_pair_, detail::pair_input<W>(p, pair_i, pair_j, pair_d, pair_squared), dt, history);
      for (int l = 0; l < W; ++l) {
        stored(l) = {lane(history.tangential_displacement_m, l), lane(history.rolling_torque_Nm, l)};
        add(pair_i[l], pair_j[l], lane(c.law.force_N, l), lane(c.torque_i_Nm, l), lane(c.torque_j_Nm, l));
      }
    }
  }
  for (std::size_t l = 0; l < waiting; ++l) one_at_a_time(l);  // the last touching pairs
  kept.contacts = contacts;
}

#if defined(__x86_64__)
// The four-lane pair pass, compiled for AVX2 (chosen at run time where the processor has it);
// the others are compiled for the build's baseline (SSE2 on every x86-64).
struct SpherePairs {
  [[gnu::target("avx2")]] static void four_lanes(DemSystem& s, std::size_t first, std::size_t last, double dt,
                                                  DemSystem::PartForces& kept) {
    s.sphere_pairs<4>(first, last, dt, kept);
  }
};
#endif

// The contacts of owners [first, last): each touching pair's force and torques added to its
// spheres or kept (compute_forces), each sphere-wall contact recorded; a pair that parted gets
// its history reset.
void DemSystem::force_pass(int part, double dt) {
  Particles& p = particles_;
  const std::size_t first = partition_.first(part);
  const std::size_t last = partition_.last(part);
  PartForces& kept = part_forces_[static_cast<std::size_t>(part)];
  std::vector<WallForce>& walls = kept.walls;
  kept.crossing.clear();
  kept.late.clear();
  walls.clear();
  for (std::size_t i = first; i < last; ++i) {
    p.force_N[i] = p.mass_kg[i] * settings_.gravity_m_s2 + p.external_force_N[i];
    p.torque_Nm[i].setZero();
  }
  switch (lanes_) {
#if defined(__x86_64__)
    case 4:
      SpherePairs::four_lanes(*this, first, last, dt, kept);
      break;
#endif
    case 2:
      sphere_pairs<2>(first, last, dt, kept);
      break;
    default:
      sphere_pairs<1>(first, last, dt, kept);
  }
  if (walls_.empty()) return;
  for (std::size_t i = first; i < last; ++i) {
    // Sphere-wall contacts: the wall is a body of infinite radius and mass moving with its
    // velocity and not turning.
    for (std::size_t w = 0; w < walls_.size(); ++w) {
      ContactHistory& history = wall_history_[w][i];
      // The contact: with the plane, or with the sieve's solid part nearest the centre.
      const std::optional<detail::WallTouch> touch = detail::wall_touch(walls_[w], p, i);
      if (!touch) {
        history = ContactHistory{};
        continue;
      }
      const PairConstants pair = wall_constants(wall_pair_, p.radius_m[i], p.mass_kg[i]);
      const ContactForce f = hertz_mindlin(pair, detail::wall_kinematics(walls_[w], p, i, *touch), dt, history);
      // The spring along the contact normal, seen along the wall's normal (a sieve's bar
      // edges push at a slant: cosine < 1).
      const double cosine = touch->normal.dot(walls_[w].normal);
      walls.push_back({i, w, f.force_N,
                       -touch->arm_m * touch->normal.cross(f.tangential_force_N) + f.rolling_torque_Nm,
                       hertz_normal_stiffness_N_m(pair, pair.effective_radius_m, touch->overlap_m) * cosine * cosine,
                       hertz_elastic_normal_force_N(pair, pair.effective_radius_m, touch->overlap_m) * cosine});
    }
  }
}

// After every part's pass, what part `part`'s spheres still lack, in pair order
// (compute_forces): the lower parts' crossing forces, its own late spheres' forces, the higher
// parts' crossing forces; then the sphere-wall forces and the half kick.
void DemSystem::add_kept_forces(int part, double kick_dt) {
  Particles& p = particles_;
  const std::size_t first = partition_.first(part);
  const std::size_t last = partition_.last(part);
  const auto add = [&](const auto& r) {  // a SphereForce or a WallForce
    p.force_N[r.sphere] += r.force_N;
    p.torque_Nm[r.sphere] += r.torque_Nm;
  };
  const auto add_crossing = [&](int from) {
    for (const SphereForce& r : part_forces_[static_cast<std::size_t>(from)].crossing) {
      if (r.sphere >= first && r.sphere < last) add(r);
    }
  };
  for (int lower = 0; lower < part; ++lower) add_crossing(lower);
  const PartForces& kept = part_forces_[static_cast<std::size_t>(part)];
  for (const SphereForce& r : kept.late) add(r);
  for (int higher = part + 1; higher < settings_.threads; ++higher) add_crossing(higher);
  for (const WallForce& r : kept.walls) add(r);
  if (kick_dt > 0.0) {
    for (std::size_t i = first; i < last; ++i) {
      if (write_prefetch_ && i + write_prefetch_ahead < last) {
        detail::prefetch_for_write(&p.velocity_m_s[i + write_prefetch_ahead]);
        detail::prefetch_for_write(&p.angular_velocity_rad_s[i + write_prefetch_ahead]);
      }
      kick(p, i, kick_dt);
    }
  }
}

// The contact count, the contact force sum (in owner order) and the walls' forces (in part
// order, which is sphere order): the same for any thread count.
void DemSystem::total_contacts() {
  contacts_ = 0;
  contact_force_sum_N_ = 0.0;
  for (const PartForces& part : part_forces_) contacts_ += part.contacts;
  for (const double sum : owner_force_sum_N_) contact_force_sum_N_ += sum;
  for (PlaneWall& wall : walls_) {
    wall.force_on_wall_N.setZero();
    wall.contact_stiffness_N_m = 0.0;
    wall.elastic_normal_force_N = 0.0;
  }
  for (const PartForces& part : part_forces_) {
    for (const WallForce& r : part.walls) {
      PlaneWall& wall = walls_[r.wall];
      wall.force_on_wall_N -= r.force_N;
      wall.contact_stiffness_N_m += r.stiffness_N_m;
      wall.elastic_normal_force_N += r.elastic_normal_force_N;
    }
  }
  for (PlaneWall& wall : walls_) wall.normal_force_N = -wall.force_on_wall_N.dot(wall.normal);
}

// Large systems are sorted at every sort_every_builds-th build (the first included): a
// sort costs about a build, and the spheres stay close to their places for several builds.
void DemSystem::rebuild_neighbors() {
  constexpr long sort_every_builds = 4;
  const std::size_t n = particles_.size();
  if (n >= settings_.sort_min_spheres && neighbors_.builds() % sort_every_builds == 0) {
    const std::vector<std::size_t> order = neighbors_.locality_order(particles_);
    std::vector<std::size_t> new_index(n);
    for (std::size_t k = 0; k < n; ++k) new_index[order[k]] = k;
    particles_.reorder(order);
    for (auto& history : wall_history_) history = gathered(history, order);
    neighbors_.renumber(new_index, n);
  }
  neighbors_.build(particles_, settings_.threads);
  split_parts();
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
  double largest_step = 0.0;  // squared
  const bool periodic = settings_.periodic.any();
  // Each part its own spheres, whose velocities its thread wrote last (the closing kick).
#pragma omp parallel num_threads(settings_.threads) reduction(max : largest_step)
  {
    const int t = thread_id(), threads = thread_count();
    for (int part = t; part < settings_.threads; part += threads) {
      const std::size_t last = partition_.last(part);
      for (std::size_t i = partition_.first(part); i < last; ++i) {
        if (write_prefetch_ && i + write_prefetch_ahead < last) {
          detail::prefetch_for_write(&p.position_m[i + write_prefetch_ahead]);
        }
        kick(p, i, dt);
        largest_step = std::max(largest_step, p.velocity_m_s[i].squaredNorm());
        p.position_m[i] += dt * p.velocity_m_s[i];
        if (periodic) settings_.periodic.wrap(p.position_m[i]);
      }
    }
  }
  move_walls(dt);
  neighbors_.moved(largest_step * dt * dt);
  if (neighbors_.due()) rebuild_neighbors();
  compute_forces(dt, dt);
  time_s_ += dt;
  ++steps_;
  if (settings_.threads > 1 && settings_.rebalance_every_steps > 0 &&
      ++steps_since_cut_ >= settings_.rebalance_every_steps) {
    rebalance_parts();
  }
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
        passed_.push_back({time_s_, w, p.mass_kg[i], p.radius_m[i], static_cast<int>(p.grain[i]), p.id[i]});
      }
    }
  }
  if (!any) return;
  // Compact the arrays; the new index of each kept sphere maps the histories over.
  std::vector<std::size_t> new_index(p.size(), NeighborList::removed_sphere);
  std::vector<std::size_t> kept_spheres;
  for (std::size_t i = 0; i < p.size(); ++i) {
    if (gone[i]) continue;
    new_index[i] = kept_spheres.size();
    kept_spheres.push_back(i);
  }
  const std::size_t kept = kept_spheres.size();
  p.reorder(kept_spheres);
  for (auto& history : wall_history_) history = gathered(history, kept_spheres);
  neighbors_.renumber(new_index, kept);
  neighbors_.build(p, settings_.threads);
  split_parts();
}

void DemSystem::scale_periodic_cell(double factor) {
  const PeriodicBox& box = settings_.periodic;
  if (!box.any()) throw std::invalid_argument("scale_periodic_cell: the system has no periodic axis");
  if (!walls_.empty()) throw std::invalid_argument("scale_periodic_cell: the system has walls; accepted: none");
  if (!(factor >= 0.9 && factor <= 1.1)) {
    throw std::invalid_argument("scale_periodic_cell: factor " + text(factor) + " outside the accepted [0.9, 1.1]");
  }
  PeriodicBox scaled = box;
  for (int a = 0; a < 3; ++a) {
    if (box.periodic[a]) scaled.upper_m[a] = box.lower_m[a] + factor * (box.upper_m[a] - box.lower_m[a]);
  }
  check_periodic_cell(scaled, particles_, settings_.skin_m);
  for (Eigen::Vector3d& x : particles_.position_m) {
    for (int a = 0; a < 3; ++a) {
      if (box.periodic[a]) x[a] = box.lower_m[a] + factor * (x[a] - box.lower_m[a]);
    }
  }
  settings_.periodic = scaled;
  neighbors_.set_box(scaled);
  rebuild_neighbors();
  compute_forces(0.0, 0.0);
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
        e.elastic_J += hertz_elastic_energy_J(sphere_pair_, r, overlap);
      }
    }
    for (const PlaneWall& wall : walls_) {
      const double overlap = p.radius_m[i] - (p.position_m[i] - wall.nearest_solid_point(p.position_m[i])).norm();
      if (overlap > 0.0 && (wall.touched_at_nearest_point() || wall.distance(p.position_m[i]) > 0.0)) {
        e.elastic_J += hertz_elastic_energy_J(wall_pair_, p.radius_m[i], overlap);
      }
    }
  }
  return e;
}

}  // namespace suffusion::dem
