// A DEM system: spheres, plane walls and the contact law, advanced by velocity Verlet
// (translation and rotation, second order; LIGGGHTS `fix nve/sphere` does the same: half
// kick, drift, forces, half kick). Forces are computed over the Verlet list in parallel with
// OpenMP: the threads take contiguous ranges of owners with equal work and add each touching
// pair's force to its spheres in pair order, so that results do not depend on the thread count
// except through the wall servos' sums (system.cpp says how). Large systems are sorted along a
// Morton curve at neighbour-list builds (Particles::id names a sphere through that).
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <stdexcept>
#include <vector>

#include "suffusion/dem/contact_list.hpp"
#include "suffusion/dem/hertz_mindlin.hpp"
#include "suffusion/dem/material.hpp"
#include "suffusion/dem/neighbor_list.hpp"
#include "suffusion/dem/particles.hpp"
#include "suffusion/dem/thread_partition.hpp"
#include "suffusion/dem/walls.hpp"

namespace suffusion::dem {

struct DemSettings {
  double time_step_s = 0.0;
  Eigen::Vector3d gravity_m_s2 = Eigen::Vector3d::Zero();
  double skin_m = 0.0;      // Verlet skin; 0: a tenth of the smallest radius
  int threads = 1;
  PeriodicBox periodic;     // periodic axes (none by default)
  // The time step may be at most this fraction of the smallest Rayleigh time step.
  double rayleigh_fraction = 0.2;
  // Run anyway, watched: every 100 steps the mechanical energy (kinetic, elastic, gravity's
  // potential) may not exceed twice its initial value while the walls stand still.
  bool allow_unstable_time_step = false;
  // Systems of at least this many spheres are reordered along a space-filling curve at every
  // fourth neighbour-list build, for memory locality; smaller ones keep their order (their
  // arrays sit in cache, and sorting would gain nothing).
  std::size_t sort_min_spheres = 4096;
  // Touching pairs evaluated at once by the contact law: 0, the most this processor runs (4
  // with AVX2, else 2); 1, 2 or 4 to choose. Results are the same bits for every choice.
  int contact_lanes = 0;
  // With several threads: every this many steps the spheres are cut anew among the threads
  // by the threads' measured force times, so that they finish together (0: cut by the count
  // of spheres and listed pairs alone). Results are the same bits for any cut.
  int rebalance_every_steps = 50;
};

// Thrown for a time step above the stability limit (unless allowed) and for a run whose
// energy grows without a source (the watch of an allowed unstable time step).
struct UnstableTimeStep : std::runtime_error {
  using std::runtime_error::runtime_error;
};

struct EnergyBudget {
  double kinetic_J = 0.0;    // translation + rotation
  double elastic_J = 0.0;    // normal Hertz springs: 8/15 E* sqrt(R*) delta^(5/2)
  double potential_J = 0.0;  // -m g . x
  double total() const { return kinetic_J + elastic_J + potential_J; }
};

class DemSystem {
 public:
  // particle_material for sphere-sphere contacts, wall_material for the walls' side of a
  // sphere-wall contact (thesis Table 3.2 lists both).
  DemSystem(Particles particles, std::vector<PlaneWall> walls, const Material& particle_material,
            const Material& wall_material, const DemSettings& settings);

  void step();
  void run(long steps);

  const Particles& particles() const { return particles_; }
  Particles& particles() { return particles_; }
  const std::vector<PlaneWall>& walls() const { return walls_; }
  std::vector<PlaneWall>& walls() { return walls_; }
  double time_s() const { return time_s_; }
  long steps() const { return steps_; }
  double time_step_s() const { return settings_.time_step_s; }
  int contact_lanes() const { return lanes_; }  // the touching pairs the law takes at once
  // The first sphere of each thread's part, and the sphere count last: the current cut.
  const std::vector<std::size_t>& part_starts() const { return partition_.starts(); }
  const NeighborList& neighbors() const { return neighbors_; }
  const PeriodicBox& box() const { return settings_.periodic; }
  std::size_t contacts() const { return contacts_; }  // touching sphere pairs, last step
  // Mean magnitude of the sphere-sphere contact forces of the last step (0 without contacts).
  double mean_contact_force_N() const { return contacts_ ? contact_force_sum_N_ / static_cast<double>(contacts_) : 0.0; }
  // Gravity is set per stage (sample preparation runs without it, thesis §3.2.2).
  void set_gravity(const Eigen::Vector3d& gravity_m_s2) { settings_.gravity_m_s2 = gravity_m_s2; }
  const Eigen::Vector3d& gravity() const { return settings_.gravity_m_s2; }
  // Grain-grain friction is set per stage too: a preparation may pack with a lower one than
  // the test's (a denser sample); the checkpoint records the friction in force.
  void set_sphere_friction(double friction) { sphere_pair_.friction = friction; }
  double sphere_friction() const { return sphere_pair_.friction; }
  EnergyBudget energy() const;
  // Shrinks (factor < 1) or stretches the periodic cell affinely about its lower corner along
  // its periodic axes, as LIGGGHTS' `change_box ... remap` does: positions and the cell scale,
  // velocities and contact histories stay, the list is rebuilt and the forces evaluated anew
  // (no history advanced). For compressing a periodic sample a small strain at a time; a
  // checkpoint then records the new cell. Throws std::invalid_argument without periodic axes,
  // with walls, or for a factor outside [0.9, 1.1].
  void scale_periodic_cell(double factor);
  // Every touching sphere-sphere pair and sphere-wall contact of the current state, with the
  // forces of the contact law on the current positions and velocities, evaluated as the force
  // loop does but on copies of the histories with dt = 0: the system does not change
  // (contact_list.cpp; analysis in suffusion/dem/analysis.hpp).
  ContactList contact_list() const;
  // Grains that passed the sieve walls so far, in order of passing.
  const std::vector<PassedGrain>& passed() const { return passed_; }

  // The largest time step allowed: rayleigh_fraction of the smallest sphere's Rayleigh step.
  static double stable_time_step_s(const Particles& particles, const Material& material,
                                   double rayleigh_fraction);

 private:
  friend struct StateAccess;  // checkpoint and restore (system_checkpoint.cpp)
  friend struct SpherePairs;  // the AVX2 pair pass (system.cpp)
  // A contact's force and torque on one sphere, kept to be added after the force pass.
  struct SphereForce {
    std::size_t sphere;
    Eigen::Vector3d force_N, torque_Nm;
  };
  // A sphere-wall contact's force and torque on the sphere, and what the wall's servo reads.
  struct WallForce {
    std::size_t sphere, wall;
    Eigen::Vector3d force_N, torque_Nm;
    double stiffness_N_m, elastic_normal_force_N;
  };
  // What a part's force pass keeps and counts: forces on other parts' spheres (crossing) and
  // on its own late spheres, in pair order; its sphere-wall contacts; its touching sphere
  // pairs. Aligned to cache lines: the vectors' ends move at every push, and two parts'
  // sharing a line would bounce it between the cores.
  struct alignas(64) PartForces {
    std::vector<SphereForce> crossing, late;
    std::vector<WallForce> walls;
    std::size_t contacts = 0;
    double busy_s = 0.0;  // in the force pass and the kept forces since the last cut
  };
  // history_dt 0: evaluate without advancing the histories; kick_dt > 0: then the closing
  // half kick of velocity Verlet.
  void compute_forces(double history_dt, double kick_dt);
  // Part `part` (its owners, partition_) evaluates its pairs and
  // sphere-wall contacts; add_kept_forces then adds what was kept for its spheres.
  void force_pass(int part, double dt);
  template <int W>
  void sphere_pairs(std::size_t first, std::size_t last, double dt, PartForces& kept);
  void add_kept_forces(int part, double kick_dt);
  void total_contacts();
  // Cuts the owners into the parts (partition_): after every change of the list, and at each
  // rebalancing.
  void split_parts();
  // New shares from the parts' measured busy times since the last cut, then split_parts.
  void rebalance_parts();
  void rebuild_neighbors();
  void move_walls(double dt);
  void remove_passed_grains();

  Particles particles_;
  std::vector<PlaneWall> walls_;
  MaterialPair sphere_pair_;
  MaterialPair wall_pair_;
  DemSettings settings_;
  int lanes_;  // settings_.contact_lanes resolved: 1, 2 or 4
  // The kicks take their spheres' lines for writing this many spheres ahead, where the
  // processor can and another thread may share the lines (write_prefetch.hpp).
  bool write_prefetch_;
  static constexpr std::size_t write_prefetch_ahead = 48;
  NeighborList neighbors_;
  std::vector<std::vector<ContactHistory>> wall_history_;  // [wall][sphere]
  ThreadPartition partition_;  // settings_.threads parts
  long steps_since_cut_ = 0;
  std::vector<PartForces> part_forces_;
  // Per owner, the force magnitudes of its touching pairs summed in row order: their sum in
  // owner order is the contact force sum, the same for any thread count.
  std::vector<double> owner_force_sum_N_;
  double time_s_ = 0.0;
  long steps_ = 0;
  std::size_t contacts_ = 0;
  double contact_force_sum_N_ = 0.0;
  std::vector<PassedGrain> passed_;
  double watched_energy_J_ = -1.0;  // energy at the start of an allowed unstable run
};

}  // namespace suffusion::dem
