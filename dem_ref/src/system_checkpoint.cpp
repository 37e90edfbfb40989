#include "suffusion/dem/system_checkpoint.hpp"

#include <array>
#include <cstdio>
#include <functional>
#include <optional>
#include <stdexcept>
#include <string>
#include <utility>

#include "checkpoint_fields.hpp"

namespace suffusion::dem {

namespace {

using Reals = std::vector<double>;
using Integers = std::vector<std::int64_t>;

constexpr std::size_t history_values = 6;  // tangential displacement (3), rolling torque (3)

std::string text(double x) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.17g", x);
  return buffer;
}

std::int64_t to_int(std::size_t n) { return static_cast<std::int64_t>(n); }

Reals flatten(const std::vector<Eigen::Vector3d>& vectors) {
  Reals out;
  out.reserve(3 * vectors.size());
  for (const Eigen::Vector3d& v : vectors) out.insert(out.end(), {v.x(), v.y(), v.z()});
  return out;
}

void append(Reals& out, const ContactHistory& h) {
  const Eigen::Vector3d& xi = h.tangential_displacement_m;
  const Eigen::Vector3d& m = h.rolling_torque_Nm;
  out.insert(out.end(), {xi.x(), xi.y(), xi.z(), m.x(), m.y(), m.z()});
}

Eigen::Vector3d vector_at(const Reals& values, std::size_t k) {
  return {values[3 * k], values[3 * k + 1], values[3 * k + 2]};
}

std::vector<Eigen::Vector3d> unflatten(const Reals& values) {
  std::vector<Eigen::Vector3d> out(values.size() / 3);
  for (std::size_t k = 0; k < out.size(); ++k) out[k] = vector_at(values, k);
  return out;
}

ContactHistory history_at(const Reals& values, std::size_t k) {
  ContactHistory h;
  h.tangential_displacement_m = vector_at(values, 2 * k);
  h.rolling_torque_Nm = vector_at(values, 2 * k + 1);
  return h;
}

[[noreturn]] void fail(const std::string& what) {
  throw std::runtime_error("DEM checkpoint: " + what);
}

std::size_t count(std::int64_t n, const std::string& what) {
  if (n < 0) fail(what + " is negative (" + std::to_string(n) + ")");
  return static_cast<std::size_t>(n);
}

void same(double stored, double here, const std::string& what) {
  if (stored != here) fail("its " + what + " is " + text(stored) + ", this system's " + text(here));
}

// What a checkpoint holds of a system besides its step and time.
struct State {
  Particles particles;
  std::vector<std::size_t> row_start, partner;  // the Verlet list's rows
  std::vector<ContactHistory> history;          // per listed pair
  double largest_displacement_m = 0.0;
  long builds = 0;
  std::vector<PlaneWall> walls;
  std::vector<std::vector<ContactHistory>> wall_history;  // [wall][sphere]
  std::vector<PassedGrain> passed;
  Eigen::Vector3d gravity_m_s2 = Eigen::Vector3d::Zero();
  double watched_energy_J = 0.0;
  double contact_force_sum_N = 0.0;
  std::size_t contacts = 0;
  // Compared on restore with the system's, which must match.
  double time_step_s = 0.0, skin_m = 0.0;
  PeriodicBox box;
  MaterialPair sphere_pair{}, wall_pair{};
  // On restore, the checkpoint's counts that size its arrays (the walls' is the system's).
  std::size_t spheres = 0, pairs = 0;
};

using RealField = detail::Field<State, double>;
using IntegerField = detail::Field<State, std::int64_t>;

const auto one = detail::fixed<State>(1);

RealField real(std::string name, double State::*member) {
  return {std::move(name), [=](const State& s) { return Reals{s.*member}; },
          [=](State& s, const Reals& v) { s.*member = v[0]; }, one, "one value"};
}

// Compared, not restored: the checkpoint's values must be this system's, element k named names[k].
template <class T>
detail::Field<State, T> compared(std::string name, std::function<std::vector<T>(const State&)> save,
                                 std::vector<std::string> names, std::string per) {
  const std::size_t size = names.size();
  return {std::move(name), save,
          [=](State& s, const std::vector<T>& stored) {
            const std::vector<T> here = save(s);
            for (std::size_t k = 0; k < size; ++k) {
              same(static_cast<double>(stored[k]), static_cast<double>(here[k]), names[k]);
            }
          },
          detail::fixed<State>(size), std::move(per)};
}

RealField compared_material(const std::string& side, MaterialPair State::*member) {
  const auto values = [=](const State& s) {
    const MaterialPair& m = s.*member;
    return Reals{m.effective_modulus_Pa, m.effective_shear_Pa, m.friction, m.rolling_friction, m.damping_ratio};
  };
  std::vector<std::string> names;
  for (const char* name : {"E* [Pa]", "G* [Pa]", "friction", "rolling friction", "damping ratio"}) {
    names.push_back(side + " contacts' " + name);
  }
  return compared<double>("system." + side + "_material", values, names,
                          "E*, G*, friction, rolling friction, damping ratio");
}

RealField sphere_vectors(std::string name, std::vector<Eigen::Vector3d> Particles::*member) {
  return {std::move(name), [=](const State& s) { return flatten(s.particles.*member); },
          [=](State& s, const Reals& v) { s.particles.*member = unflatten(v); },
          [](const State& s) { return 3 * s.spheres; }, "3 per sphere"};
}

RealField sphere_reals(std::string name, std::vector<double> Particles::*member) {
  return {std::move(name), [=](const State& s) { return s.particles.*member; },
          [=](State& s, const Reals& v) { s.particles.*member = v; }, [](const State& s) { return s.spheres; },
          "1 per sphere"};
}

RealField wall_vectors(std::string name, Eigen::Vector3d PlaneWall::*member) {
  return {std::move(name),
          [=](const State& s) {
            Reals out;
            for (const PlaneWall& w : s.walls) {
              const Eigen::Vector3d& x = w.*member;
              out.insert(out.end(), {x.x(), x.y(), x.z()});
            }
            return out;
          },
          [=](State& s, const Reals& v) {
            for (std::size_t w = 0; w < s.walls.size(); ++w) s.walls[w].*member = vector_at(v, w);
          },
          [](const State& s) { return 3 * s.walls.size(); }, "3 per wall"};
}

RealField wall_reals(std::string name, double PlaneWall::*member) {
  return {std::move(name),
          [=](const State& s) {
            Reals out;
            for (const PlaneWall& w : s.walls) out.push_back(w.*member);
            return out;
          },
          [=](State& s, const Reals& v) {
            for (std::size_t w = 0; w < s.walls.size(); ++w) s.walls[w].*member = v[w];
          },
          [](const State& s) { return s.walls.size(); }, "1 per wall"};
}

// An optional part of each wall (servo, sieve, extent): its values, zeros without; set here
// on every wall, and reset by wall_has where the wall has none.
template <class Part, std::size_t N>
RealField wall_part(std::string name, std::optional<Part> PlaneWall::*member, std::array<double Part::*, N> values,
                    std::string per) {
  return {std::move(name),
          [=](const State& s) {
            Reals out;
            for (const PlaneWall& w : s.walls) {
              const Part part = (w.*member).value_or(Part{});
              for (double Part::*value : values) out.push_back(part.*value);
            }
            return out;
          },
          [=](State& s, const Reals& v) {
            for (std::size_t w = 0; w < s.walls.size(); ++w) {
              Part part;
              for (std::size_t k = 0; k < N; ++k) part.*values[k] = v[N * w + k];
              s.walls[w].*member = part;
            }
          },
          [](const State& s) { return N * s.walls.size(); }, std::move(per)};
}

template <class Part>
IntegerField wall_has(std::string name, std::optional<Part> PlaneWall::*member) {
  return {std::move(name),
          [=](const State& s) {
            Integers out;
            for (const PlaneWall& w : s.walls) out.push_back((w.*member).has_value());
            return out;
          },
          [=](State& s, const Integers& v) {
            for (std::size_t w = 0; w < s.walls.size(); ++w) {
              if (!v[w]) (s.walls[w].*member).reset();
            }
          },
          [](const State& s) { return s.walls.size(); }, "1 per wall"};
}

RealField passed_reals(std::string name, double PassedGrain::*member) {
  return {std::move(name),
          [=](const State& s) {
            Reals out;
            for (const PassedGrain& g : s.passed) out.push_back(g.*member);
            return out;
          },
          [=](State& s, const Reals& v) {
            for (std::size_t k = 0; k < s.passed.size(); ++k) s.passed[k].*member = v[k];
          },
          [](const State& s) { return s.passed.size(); }, "1 per passed grain"};
}

std::size_t passed_grains(const State& s) { return s.passed.size(); }

// Every array of the checkpoint but its format version. On restore in this order: the
// settings that must match first, then the state.
const detail::Fields<State>& fields() {
  static const detail::Fields<State> list{
      compared<double>("system.time_step_s", [](const State& s) { return Reals{s.time_step_s}; },
                       {"time step [s]"}, "one value"),
      compared<double>("system.skin_m", [](const State& s) { return Reals{s.skin_m}; }, {"Verlet skin [m]"},
                       "one value"),
      compared<double>("system.periodic_lower_m",
                       [](const State& s) { return Reals{s.box.lower_m.x(), s.box.lower_m.y(), s.box.lower_m.z()}; },
                       {"periodic box's lower x [m]", "periodic box's lower y [m]", "periodic box's lower z [m]"},
                       "x, y, z"),
      compared<double>("system.periodic_upper_m",
                       [](const State& s) { return Reals{s.box.upper_m.x(), s.box.upper_m.y(), s.box.upper_m.z()}; },
                       {"periodic box's upper x [m]", "periodic box's upper y [m]", "periodic box's upper z [m]"},
                       "x, y, z"),
      compared<std::int64_t>(
          "system.periodic_axes",
          [](const State& s) { return Integers{s.box.periodic.x(), s.box.periodic.y(), s.box.periodic.z()}; },
          {"periodicity along x (1 periodic, 0 not)", "periodicity along y (1 periodic, 0 not)",
           "periodicity along z (1 periodic, 0 not)"},
          "x, y, z"),
      compared_material("sphere", &State::sphere_pair),
      compared_material("wall", &State::wall_pair),

      sphere_vectors("particles.position_m", &Particles::position_m),
      sphere_vectors("particles.velocity_m_s", &Particles::velocity_m_s),
      sphere_vectors("particles.angular_velocity_rad_s", &Particles::angular_velocity_rad_s),
      sphere_vectors("particles.force_N", &Particles::force_N),
      sphere_vectors("particles.torque_Nm", &Particles::torque_Nm),
      sphere_vectors("particles.external_force_N", &Particles::external_force_N),
      sphere_reals("particles.radius_m", &Particles::radius_m),
      sphere_reals("particles.mass_kg", &Particles::mass_kg),
      sphere_reals("particles.inertia_kg_m2", &Particles::inertia_kg_m2),
      IntegerField{"particles.grain",
                   [](const State& s) {
                     Integers out;
                     for (const Grain g : s.particles.grain) out.push_back(static_cast<std::int64_t>(g));
                     return out;
                   },
                   [](State& s, const Integers& v) {
                     s.particles.grain.clear();
                     for (const std::int64_t g : v) {
                       if (g != 0 && g != 1) fail("grain " + std::to_string(g) + " is neither 0 (coarse) nor 1 (fine)");
                       s.particles.grain.push_back(static_cast<Grain>(g));
                     }
                   },
                   [](const State& s) { return s.spheres; }, "1 per sphere"},
      IntegerField{"particles.id",
                   [](const State& s) {
                     Integers out;
                     for (const std::size_t i : s.particles.id) out.push_back(to_int(i));
                     return out;
                   },
                   [](State& s, const Integers& v) {
                     s.particles.id.clear();
                     for (const std::int64_t i : v) s.particles.id.push_back(count(i, "an id"));
                   },
                   [](const State& s) { return s.spheres; }, "1 per sphere"},

      IntegerField{"neighbors.row_start",
                   [](const State& s) {
                     Integers out;
                     for (const std::size_t k : s.row_start) out.push_back(to_int(k));
                     return out;
                   },
                   [](State& s, const Integers& start) {
                     const std::size_t n = s.spheres, pairs = s.pairs;
                     s.row_start.assign(n + 1, 0);
                     for (std::size_t i = 0; i <= n; ++i) {
                       s.row_start[i] = count(start[i], "a neighbour row start");
                       if ((i == 0 && s.row_start[i] != 0) || (i > 0 && s.row_start[i] < s.row_start[i - 1]) ||
                           s.row_start[i] > pairs) {
                         fail("neighbour rows are not increasing from 0 to the pair count " + std::to_string(pairs) +
                              " (row " + std::to_string(i) + " starts at " + std::to_string(start[i]) + ")");
                       }
                     }
                     if (s.row_start[n] != pairs) {
                       fail("neighbour rows end at " + std::to_string(s.row_start[n]) + ", not at " +
                            std::to_string(pairs) + " pairs");
                     }
                   },
                   [](const State& s) { return s.spheres + 1; }, "spheres + 1"},
      IntegerField{"neighbors.partner",
                   [](const State& s) {
                     Integers out;
                     for (const std::size_t j : s.partner) out.push_back(to_int(j));
                     return out;
                   },
                   [](State& s, const Integers& v) {
                     s.partner.assign(v.size(), 0);
                     for (std::size_t k = 0; k < v.size(); ++k) {
                       s.partner[k] = count(v[k], "a neighbour");
                       if (s.partner[k] >= s.spheres) {
                         fail("neighbour " + std::to_string(s.partner[k]) + " of " + std::to_string(s.spheres) +
                              " spheres");
                       }
                     }
                   }},
      RealField{"neighbors.history",
                [](const State& s) {
                  Reals out;
                  out.reserve(history_values * s.history.size());
                  for (const ContactHistory& h : s.history) append(out, h);
                  return out;
                },
                [](State& s, const Reals& v) {
                  s.history.assign(s.pairs, ContactHistory{});
                  for (std::size_t k = 0; k < s.pairs; ++k) s.history[k] = history_at(v, k);
                },
                [](const State& s) { return history_values * s.pairs; }, "6 per listed pair"},
      real("neighbors.largest_displacement_m", &State::largest_displacement_m),
      IntegerField{"neighbors.builds", [](const State& s) { return Integers{s.builds}; },
                   [](State& s, const Integers& v) { s.builds = static_cast<long>(v[0]); }, one, "one value"},

      wall_vectors("walls.point_m", &PlaneWall::point_m),
      wall_vectors("walls.normal", &PlaneWall::normal),
      wall_vectors("walls.velocity_m_s", &PlaneWall::velocity_m_s),
      wall_vectors("walls.force_on_wall_N", &PlaneWall::force_on_wall_N),
      wall_reals("walls.normal_force_N", &PlaneWall::normal_force_N),
      wall_reals("walls.elastic_normal_force_N", &PlaneWall::elastic_normal_force_N),
      wall_reals("walls.contact_stiffness_N_m", &PlaneWall::contact_stiffness_N_m),
      wall_part("walls.servo", &PlaneWall::servo,
                std::array{&StressServo::target_stress_Pa, &StressServo::area_m2, &StressServo::gain_m_per_s_Pa,
                           &StressServo::max_speed_m_s},
                "4 per wall"),
      wall_has("walls.has_servo", &PlaneWall::servo),
      wall_part("walls.sieve", &PlaneWall::sieve, std::array{&SieveOpenings::opening_m, &SieveOpenings::pitch_m},
                "2 per wall"),
      wall_has("walls.has_sieve", &PlaneWall::sieve),
      wall_part("walls.extent", &PlaneWall::extent, std::array{&PlateExtent::half_u_m, &PlateExtent::half_v_m},
                "2 per wall"),
      wall_has("walls.has_extent", &PlaneWall::extent),
      RealField{"walls.history",
                [](const State& s) {
                  Reals out;
                  out.reserve(history_values * s.walls.size() * s.particles.size());
                  for (const auto& histories : s.wall_history) {
                    for (const ContactHistory& h : histories) append(out, h);
                  }
                  return out;
                },
                [](State& s, const Reals& v) {
                  const std::size_t n = s.spheres;
                  s.wall_history.assign(s.walls.size(), std::vector<ContactHistory>(n));
                  for (std::size_t w = 0; w < s.walls.size(); ++w) {
                    for (std::size_t i = 0; i < n; ++i) s.wall_history[w][i] = history_at(v, w * n + i);
                  }
                },
                [](const State& s) { return history_values * s.walls.size() * s.spheres; },
                "6 per wall and sphere"},

      passed_reals("passed.time_s", &PassedGrain::time_s),
      passed_reals("passed.mass_kg", &PassedGrain::mass_kg),
      passed_reals("passed.radius_m", &PassedGrain::radius_m),
      IntegerField{"passed.wall",
                   [](const State& s) {
                     Integers out;
                     for (const PassedGrain& g : s.passed) out.push_back(to_int(g.wall));
                     return out;
                   },
                   [](State& s, const Integers& v) {
                     for (std::size_t k = 0; k < s.passed.size(); ++k) {
                       s.passed[k].wall = count(v[k], "a passed grain's wall");
                       if (s.passed[k].wall >= s.walls.size()) {
                         fail("a passed grain's wall " + std::to_string(s.passed[k].wall) + " of " +
                              std::to_string(s.walls.size()));
                       }
                     }
                   },
                   passed_grains, "1 per passed grain"},
      IntegerField{"passed.grain",
                   [](const State& s) {
                     Integers out;
                     for (const PassedGrain& g : s.passed) out.push_back(g.grain);
                     return out;
                   },
                   [](State& s, const Integers& v) {
                     for (std::size_t k = 0; k < s.passed.size(); ++k) s.passed[k].grain = static_cast<int>(v[k]);
                   },
                   passed_grains, "1 per passed grain"},
      IntegerField{"passed.id",
                   [](const State& s) {
                     Integers out;
                     for (const PassedGrain& g : s.passed) out.push_back(to_int(g.id));
                     return out;
                   },
                   [](State& s, const Integers& v) {
                     for (std::size_t k = 0; k < s.passed.size(); ++k) {
                       s.passed[k].id = count(v[k], "a passed grain's id");
                     }
                   },
                   passed_grains, "1 per passed grain"},

      RealField{"system.gravity_m_s2",
                [](const State& s) { return Reals{s.gravity_m_s2.x(), s.gravity_m_s2.y(), s.gravity_m_s2.z()}; },
                [](State& s, const Reals& v) { s.gravity_m_s2 = {v[0], v[1], v[2]}; }, detail::fixed<State>(3),
                "x, y, z"},
      real("system.watched_energy_J", &State::watched_energy_J),
      real("system.contact_force_sum_N", &State::contact_force_sum_N),
      IntegerField{"system.contacts", [](const State& s) { return Integers{to_int(s.contacts)}; },
                   [](State& s, const Integers& v) { s.contacts = count(v[0], "the contact count"); }, one,
                   "one value"},
  };
  return list;
}

}  // namespace

// The one place that reads and writes the private state of DemSystem and NeighborList.
struct StateAccess {
  static State state(const DemSystem& s);
  static void commit(DemSystem& s, State&& next, const Checkpoint& c);
};

State StateAccess::state(const DemSystem& s) {
  const NeighborList& list = s.neighbors_;
  const DemSettings& settings = s.settings_;
  State state;
  state.particles = s.particles_;
  state.row_start = list.row_start_;
  state.partner = list.partner_;
  state.history = list.history_;
  state.largest_displacement_m = list.largest_displacement_m_;
  state.builds = list.builds_;
  state.walls = s.walls_;
  state.wall_history = s.wall_history_;
  state.passed = s.passed_;
  state.gravity_m_s2 = settings.gravity_m_s2;
  state.watched_energy_J = s.watched_energy_J_;
  state.contact_force_sum_N = s.contact_force_sum_N_;
  state.contacts = s.contacts_;
  state.time_step_s = settings.time_step_s;
  state.skin_m = settings.skin_m;
  state.box = settings.periodic;
  state.sphere_pair = s.sphere_pair_;
  state.wall_pair = s.wall_pair_;
  state.spheres = s.particles_.size();
  state.pairs = list.partner_.size();
  return state;
}

void StateAccess::commit(DemSystem& s, State&& next, const Checkpoint& c) {
  s.particles_ = std::move(next.particles);
  s.walls_ = std::move(next.walls);
  s.wall_history_ = std::move(next.wall_history);
  s.passed_ = std::move(next.passed);
  NeighborList& list = s.neighbors_;
  list.row_start_ = std::move(next.row_start);
  list.partner_ = std::move(next.partner);
  list.index_owners();
  list.history_ = std::move(next.history);
  list.touched_.assign(next.pairs, 1);  // "may have a history": the next evaluation resets the parted
  list.largest_displacement_m_ = next.largest_displacement_m;
  list.builds_ = next.builds;
  s.split_parts();
  s.settings_.gravity_m_s2 = next.gravity_m_s2;
  s.watched_energy_J_ = next.watched_energy_J;
  s.contact_force_sum_N_ = next.contact_force_sum_N;
  s.contacts_ = next.contacts;
  s.time_s_ = c.time_s;
  s.steps_ = static_cast<long>(c.step);
}

Checkpoint checkpoint(const DemSystem& system) {
  Checkpoint c;
  c.step = system.steps();
  c.time_s = system.time_s();
  c.integers["format_version"] = {checkpoint_format_version};
  detail::save_fields(fields(), StateAccess::state(system), c);
  return c;
}

void restore(DemSystem& system, const Checkpoint& checkpoint) {
  const std::string what = "DEM checkpoint";
  const Integers& version = detail::array<std::int64_t>(checkpoint, "format_version", what);
  if (version.size() != 1) fail("array 'format_version' has " + std::to_string(version.size()) + " values, expected 1");
  if (version[0] != checkpoint_format_version) {
    fail("format version " + std::to_string(version[0]) + ", this build reads " +
         std::to_string(checkpoint_format_version));
  }
  // The same set-up: sphere count (spheres plus grains passed since) and walls; everything is
  // read into new state first, so that a wrong array leaves the system as it was.
  State next = StateAccess::state(system);
  const std::size_t n = detail::array<double>(checkpoint, "particles.radius_m", what).size();
  const std::size_t passed = detail::array<double>(checkpoint, "passed.time_s", what).size();
  const std::size_t here = system.particles().size() + system.passed().size();
  if (n + passed != here) {
    fail("it holds " + std::to_string(n) + " spheres and " + std::to_string(passed) + " passed grains (" +
         std::to_string(n + passed) + " set up), this system was set up with " + std::to_string(here) + " spheres");
  }
  if (n == 0) fail("it holds no spheres");
  const std::size_t walls = detail::array<double>(checkpoint, "walls.normal_force_N", what).size();
  if (walls != system.walls().size()) {
    fail("it has " + std::to_string(walls) + " walls, this system has " + std::to_string(system.walls().size()));
  }
  next.spheres = n;
  next.pairs = detail::array<std::int64_t>(checkpoint, "neighbors.partner", what).size();
  next.passed.resize(passed);
  detail::load_fields(fields(), checkpoint, next, what);
  if (checkpoint.step < 0) fail("step " + std::to_string(checkpoint.step) + " is negative");
  StateAccess::commit(system, std::move(next), checkpoint);
}

}  // namespace suffusion::dem
