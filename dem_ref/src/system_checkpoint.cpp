#include "suffusion/dem/system_checkpoint.hpp"

#include <cstdio>
#include <stdexcept>
#include <string>
#include <utility>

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

Reals material_values(const MaterialPair& m) {
  return {m.effective_modulus_Pa, m.effective_shear_Pa, m.friction, m.rolling_friction,
          m.damping_ratio};
}

[[noreturn]] void fail(const std::string& what) {
  throw std::runtime_error("DEM checkpoint: " + what);
}

// Checked access to the arrays of a checkpoint: each must be present, with the size given.
class Arrays {
 public:
  explicit Arrays(const Checkpoint& c) : c_(c) {}

  const Reals& reals(const std::string& name) const { return find(c_.reals, name, "real"); }
  const Integers& integers(const std::string& name) const {
    return find(c_.integers, name, "integer");
  }
  const Reals& reals(const std::string& name, std::size_t size, const char* per) const {
    return sized(reals(name), name, size, per);
  }
  const Integers& integers(const std::string& name, std::size_t size, const char* per) const {
    return sized(integers(name), name, size, per);
  }
  double real(const std::string& name) const { return reals(name, 1, "one value")[0]; }
  std::int64_t integer(const std::string& name) const { return integers(name, 1, "one value")[0]; }

 private:
  template <class T>
  static const std::vector<T>& find(const std::map<std::string, std::vector<T>>& map,
                                    const std::string& name, const char* kind) {
    const auto it = map.find(name);
    if (it == map.end()) fail(std::string("missing ") + kind + " array '" + name + "'");
    return it->second;
  }
  template <class T>
  static const std::vector<T>& sized(const std::vector<T>& values, const std::string& name,
                                     std::size_t size, const char* per) {
    if (values.size() != size) {
      fail("array '" + name + "' has " + std::to_string(values.size()) + " values, expected " +
           std::to_string(size) + " (" + per + ")");
    }
    return values;
  }
  const Checkpoint& c_;
};

std::size_t count(std::int64_t n, const std::string& what) {
  if (n < 0) fail(what + " is negative (" + std::to_string(n) + ")");
  return static_cast<std::size_t>(n);
}

void same(double stored, double here, const std::string& what) {
  if (stored != here) fail("its " + what + " is " + text(stored) + ", this system's " + text(here));
}

}  // namespace

// The one place that reads and writes the private state of DemSystem and NeighborList.
struct StateAccess {
  static Checkpoint save(const DemSystem& s);
  static void load(DemSystem& s, const Checkpoint& c);
};

Checkpoint StateAccess::save(const DemSystem& s) {
  Checkpoint c;
  c.step = s.steps_;
  c.time_s = s.time_s_;
  auto& r = c.reals;
  auto& z = c.integers;
  z["format_version"] = {checkpoint_format_version};

  const Particles& p = s.particles_;
  r["particles.position_m"] = flatten(p.position_m);
  r["particles.velocity_m_s"] = flatten(p.velocity_m_s);
  r["particles.angular_velocity_rad_s"] = flatten(p.angular_velocity_rad_s);
  r["particles.force_N"] = flatten(p.force_N);
  r["particles.torque_Nm"] = flatten(p.torque_Nm);
  r["particles.external_force_N"] = flatten(p.external_force_N);
  r["particles.radius_m"] = p.radius_m;
  r["particles.mass_kg"] = p.mass_kg;
  r["particles.inertia_kg_m2"] = p.inertia_kg_m2;
  Integers& grain = z["particles.grain"];
  for (const Grain g : p.grain) grain.push_back(static_cast<std::int64_t>(g));
  Integers& id = z["particles.id"];
  for (const std::size_t i : p.id) id.push_back(to_int(i));

  const NeighborList& list = s.neighbors_;
  Integers& start = z["neighbors.row_start"];
  for (const std::size_t k : list.row_start_) start.push_back(to_int(k));
  Integers& partner = z["neighbors.partner"];
  for (const std::size_t j : list.partner_) partner.push_back(to_int(j));
  Reals& history = r["neighbors.history"];
  history.reserve(history_values * list.history_.size());
  for (const ContactHistory& h : list.history_) append(history, h);
  r["neighbors.largest_displacement_m"] = {list.largest_displacement_m_};
  z["neighbors.builds"] = {list.builds_};

  Reals& point = r["walls.point_m"];
  Reals& normal = r["walls.normal"];
  Reals& velocity = r["walls.velocity_m_s"];
  Reals& force = r["walls.force_on_wall_N"];
  Reals& normal_force = r["walls.normal_force_N"];
  Reals& elastic_force = r["walls.elastic_normal_force_N"];
  Reals& stiffness = r["walls.contact_stiffness_N_m"];
  Reals& servo = r["walls.servo"];  // target stress, area, gain, top speed; zeros without
  Reals& sieve = r["walls.sieve"];  // opening, pitch; zeros without
  Reals& extent = r["walls.extent"];  // half sides of a finite plate; zeros without
  Integers& has_extent = z["walls.has_extent"];
  Integers& has_servo = z["walls.has_servo"];
  Integers& has_sieve = z["walls.has_sieve"];
  for (const PlaneWall& w : s.walls_) {
    point.insert(point.end(), {w.point_m.x(), w.point_m.y(), w.point_m.z()});
    normal.insert(normal.end(), {w.normal.x(), w.normal.y(), w.normal.z()});
    velocity.insert(velocity.end(), {w.velocity_m_s.x(), w.velocity_m_s.y(), w.velocity_m_s.z()});
    force.insert(force.end(),
                 {w.force_on_wall_N.x(), w.force_on_wall_N.y(), w.force_on_wall_N.z()});
    normal_force.push_back(w.normal_force_N);
    elastic_force.push_back(w.elastic_normal_force_N);
    stiffness.push_back(w.contact_stiffness_N_m);
    const StressServo v = w.servo.value_or(StressServo{});
    servo.insert(servo.end(), {v.target_stress_Pa, v.area_m2, v.gain_m_per_s_Pa, v.max_speed_m_s});
    const SieveOpenings o = w.sieve.value_or(SieveOpenings{});
    sieve.insert(sieve.end(), {o.opening_m, o.pitch_m});
    has_servo.push_back(w.servo.has_value());
    has_sieve.push_back(w.sieve.has_value());
    const PlateExtent x = w.extent.value_or(PlateExtent{});
    extent.insert(extent.end(), {x.half_u_m, x.half_v_m});
    has_extent.push_back(w.extent.has_value());
  }
  Reals& wall_history = r["walls.history"];  // [wall][sphere]
  wall_history.reserve(history_values * s.walls_.size() * p.size());
  for (const auto& histories : s.wall_history_) {
    for (const ContactHistory& h : histories) append(wall_history, h);
  }

  Reals& passed_time = r["passed.time_s"];
  Reals& passed_mass = r["passed.mass_kg"];
  Reals& passed_radius = r["passed.radius_m"];
  Integers& passed_wall = z["passed.wall"];
  Integers& passed_grain = z["passed.grain"];
  Integers& passed_id = z["passed.id"];
  for (const PassedGrain& g : s.passed_) {
    passed_time.push_back(g.time_s);
    passed_mass.push_back(g.mass_kg);
    passed_radius.push_back(g.radius_m);
    passed_wall.push_back(to_int(g.wall));
    passed_grain.push_back(g.grain);
    passed_id.push_back(to_int(g.id));
  }

  const DemSettings& settings = s.settings_;
  r["system.gravity_m_s2"] = {settings.gravity_m_s2.x(), settings.gravity_m_s2.y(),
                              settings.gravity_m_s2.z()};
  r["system.watched_energy_J"] = {s.watched_energy_J_};
  r["system.contact_force_sum_N"] = {s.contact_force_sum_N_};
  z["system.contacts"] = {to_int(s.contacts_)};
  r["system.time_step_s"] = {settings.time_step_s};
  r["system.skin_m"] = {settings.skin_m};
  const PeriodicBox& box = settings.periodic;
  r["system.periodic_lower_m"] = {box.lower_m.x(), box.lower_m.y(), box.lower_m.z()};
  r["system.periodic_upper_m"] = {box.upper_m.x(), box.upper_m.y(), box.upper_m.z()};
  z["system.periodic_axes"] = {box.periodic.x(), box.periodic.y(), box.periodic.z()};
  r["system.sphere_material"] = material_values(s.sphere_pair_);
  r["system.wall_material"] = material_values(s.wall_pair_);
  return c;
}

void StateAccess::load(DemSystem& s, const Checkpoint& c) {
  const Arrays a(c);
  const std::int64_t version = a.integer("format_version");
  if (version != checkpoint_format_version) {
    fail("format version " + std::to_string(version) + ", this build reads " +
         std::to_string(checkpoint_format_version));
  }

  // The same set-up: sphere count (spheres plus grains passed since), walls, settings.
  const std::size_t n = a.reals("particles.radius_m").size();
  const std::size_t passed = a.reals("passed.time_s").size();
  const std::size_t here = s.particles_.size() + s.passed_.size();
  if (n + passed != here) {
    fail("it holds " + std::to_string(n) + " spheres and " + std::to_string(passed) +
         " passed grains (" + std::to_string(n + passed) +
         " set up), this system was set up with " + std::to_string(here) + " spheres");
  }
  if (n == 0) fail("it holds no spheres");
  const std::size_t walls = a.reals("walls.normal_force_N").size();
  if (walls != s.walls_.size()) {
    fail("it has " + std::to_string(walls) + " walls, this system has " +
         std::to_string(s.walls_.size()));
  }
  const DemSettings& settings = s.settings_;
  same(a.real("system.time_step_s"), settings.time_step_s, "time step [s]");
  same(a.real("system.skin_m"), settings.skin_m, "Verlet skin [m]");
  const Reals& lower = a.reals("system.periodic_lower_m", 3, "x, y, z");
  const Reals& upper = a.reals("system.periodic_upper_m", 3, "x, y, z");
  const Integers& axes = a.integers("system.periodic_axes", 3, "x, y, z");
  for (int d = 0; d < 3; ++d) {
    const auto k = static_cast<std::size_t>(d);
    const std::string axis(1, static_cast<char>('x' + d));
    same(lower[k], settings.periodic.lower_m[d], "periodic box's lower " + axis + " [m]");
    same(upper[k], settings.periodic.upper_m[d], "periodic box's upper " + axis + " [m]");
    same(static_cast<double>(axes[k]), settings.periodic.periodic[d] ? 1.0 : 0.0,
         "periodicity along " + axis + " (1 periodic, 0 not)");
  }
  const char* material_names[] = {"E* [Pa]", "G* [Pa]", "friction", "rolling friction",
                                  "damping ratio"};
  for (const auto& [name, pair] :
       {std::pair{"sphere", &s.sphere_pair_}, std::pair{"wall", &s.wall_pair_}}) {
    const Reals here_values = material_values(*pair);
    const Reals& stored = a.reals(std::string("system.") + name + "_material", here_values.size(),
                                  "E*, G*, friction, rolling friction, damping ratio");
    for (std::size_t k = 0; k < stored.size(); ++k) {
      same(stored[k], here_values[k], std::string(name) + " contacts' " + material_names[k]);
    }
  }

  // Everything is read into new state first: a wrong array leaves the system as it was.
  Particles p;
  p.position_m = unflatten(a.reals("particles.position_m", 3 * n, "3 per sphere"));
  p.velocity_m_s = unflatten(a.reals("particles.velocity_m_s", 3 * n, "3 per sphere"));
  p.angular_velocity_rad_s =
      unflatten(a.reals("particles.angular_velocity_rad_s", 3 * n, "3 per sphere"));
  p.force_N = unflatten(a.reals("particles.force_N", 3 * n, "3 per sphere"));
  p.torque_Nm = unflatten(a.reals("particles.torque_Nm", 3 * n, "3 per sphere"));
  p.external_force_N = unflatten(a.reals("particles.external_force_N", 3 * n, "3 per sphere"));
  p.radius_m = a.reals("particles.radius_m");
  p.mass_kg = a.reals("particles.mass_kg", n, "1 per sphere");
  p.inertia_kg_m2 = a.reals("particles.inertia_kg_m2", n, "1 per sphere");
  for (const std::int64_t g : a.integers("particles.grain", n, "1 per sphere")) {
    if (g != 0 && g != 1)
      fail("grain " + std::to_string(g) + " is neither 0 (coarse) nor 1 (fine)");
    p.grain.push_back(static_cast<Grain>(g));
  }
  for (const std::int64_t i : a.integers("particles.id", n, "1 per sphere")) p.id.push_back(count(i, "an id"));

  const Integers& start = a.integers("neighbors.row_start", n + 1, "spheres + 1");
  const Integers& partner = a.integers("neighbors.partner");
  const std::size_t pairs = partner.size();
  const Reals& history = a.reals("neighbors.history", history_values * pairs, "6 per listed pair");
  std::vector<std::size_t> row_start(n + 1);
  for (std::size_t i = 0; i <= n; ++i) {
    row_start[i] = count(start[i], "a neighbour row start");
    if ((i == 0 && row_start[i] != 0) || (i > 0 && row_start[i] < row_start[i - 1]) ||
        row_start[i] > pairs) {
      fail("neighbour rows are not increasing from 0 to the pair count " + std::to_string(pairs) +
           " (row " + std::to_string(i) + " starts at " + std::to_string(start[i]) + ")");
    }
  }
  if (row_start[n] != pairs)
    fail("neighbour rows end at " + std::to_string(row_start[n]) + ", not at " +
         std::to_string(pairs) + " pairs");
  std::vector<std::size_t> partners(pairs);
  std::vector<ContactHistory> histories(pairs);
  for (std::size_t k = 0; k < pairs; ++k) {
    partners[k] = count(partner[k], "a neighbour");
    if (partners[k] >= n)
      fail("neighbour " + std::to_string(partners[k]) + " of " + std::to_string(n) + " spheres");
    histories[k] = history_at(history, k);
  }
  const double largest_displacement = a.real("neighbors.largest_displacement_m");
  const long builds = static_cast<long>(a.integer("neighbors.builds"));

  std::vector<PlaneWall> wall_state = s.walls_;
  const Reals& point = a.reals("walls.point_m", 3 * walls, "3 per wall");
  const Reals& normal = a.reals("walls.normal", 3 * walls, "3 per wall");
  const Reals& velocity = a.reals("walls.velocity_m_s", 3 * walls, "3 per wall");
  const Reals& force = a.reals("walls.force_on_wall_N", 3 * walls, "3 per wall");
  const Reals& normal_force = a.reals("walls.normal_force_N");
  const Reals& elastic_force = a.reals("walls.elastic_normal_force_N", walls, "1 per wall");
  const Reals& stiffness = a.reals("walls.contact_stiffness_N_m", walls, "1 per wall");
  const Reals& servo = a.reals("walls.servo", 4 * walls, "4 per wall");
  const Reals& sieve = a.reals("walls.sieve", 2 * walls, "2 per wall");
  const Integers& has_servo = a.integers("walls.has_servo", walls, "1 per wall");
  const Integers& has_sieve = a.integers("walls.has_sieve", walls, "1 per wall");
  const Reals& extent = a.reals("walls.extent", 2 * walls, "2 per wall");
  const Integers& has_extent = a.integers("walls.has_extent", walls, "1 per wall");
  const Reals& wall_history =
      a.reals("walls.history", history_values * walls * n, "6 per wall and sphere");
  std::vector<std::vector<ContactHistory>> wall_histories(walls, std::vector<ContactHistory>(n));
  for (std::size_t w = 0; w < walls; ++w) {
    PlaneWall& wall = wall_state[w];
    wall.point_m = vector_at(point, w);
    wall.normal = vector_at(normal, w);
    wall.velocity_m_s = vector_at(velocity, w);
    wall.force_on_wall_N = vector_at(force, w);
    wall.normal_force_N = normal_force[w];
    wall.elastic_normal_force_N = elastic_force[w];
    wall.contact_stiffness_N_m = stiffness[w];
    wall.servo.reset();
    if (has_servo[w])
      wall.servo = StressServo{servo[4 * w], servo[4 * w + 1], servo[4 * w + 2], servo[4 * w + 3]};
    wall.sieve.reset();
    if (has_sieve[w]) wall.sieve = SieveOpenings{sieve[2 * w], sieve[2 * w + 1]};
    wall.extent.reset();
    if (has_extent[w]) wall.extent = PlateExtent{extent[2 * w], extent[2 * w + 1]};
    for (std::size_t i = 0; i < n; ++i) wall_histories[w][i] = history_at(wall_history, w * n + i);
  }

  std::vector<PassedGrain> passed_grains(passed);
  const Reals& passed_time = a.reals("passed.time_s");
  const Reals& passed_mass = a.reals("passed.mass_kg", passed, "1 per passed grain");
  const Reals& passed_radius = a.reals("passed.radius_m", passed, "1 per passed grain");
  const Integers& passed_wall = a.integers("passed.wall", passed, "1 per passed grain");
  const Integers& passed_grain = a.integers("passed.grain", passed, "1 per passed grain");
  const Integers& passed_id = a.integers("passed.id", passed, "1 per passed grain");
  for (std::size_t k = 0; k < passed; ++k) {
    const std::size_t wall = count(passed_wall[k], "a passed grain's wall");
    if (wall >= walls)
      fail("a passed grain's wall " + std::to_string(wall) + " of " + std::to_string(walls));
    passed_grains[k] = {passed_time[k], wall, passed_mass[k], passed_radius[k],
                        static_cast<int>(passed_grain[k]), count(passed_id[k], "a passed grain's id")};
  }

  const Reals& gravity = a.reals("system.gravity_m_s2", 3, "x, y, z");
  const double watched_energy = a.real("system.watched_energy_J");
  const double contact_force_sum = a.real("system.contact_force_sum_N");
  const std::size_t contacts = count(a.integer("system.contacts"), "the contact count");
  if (c.step < 0) fail("step " + std::to_string(c.step) + " is negative");

  // Commit.
  s.particles_ = std::move(p);
  s.walls_ = std::move(wall_state);
  s.wall_history_ = std::move(wall_histories);
  s.passed_ = std::move(passed_grains);
  NeighborList& list = s.neighbors_;
  list.row_start_ = std::move(row_start);
  list.partner_ = std::move(partners);
  list.index_owners();
  list.history_ = std::move(histories);
  list.touched_.assign(pairs, 1);  // "may have a history": the next evaluation resets the parted
  list.largest_displacement_m_ = largest_displacement;
  list.builds_ = builds;
  s.split_parts();
  s.settings_.gravity_m_s2 = {gravity[0], gravity[1], gravity[2]};
  s.watched_energy_J_ = watched_energy;
  s.contact_force_sum_N_ = contact_force_sum;
  s.contacts_ = contacts;
  s.time_s_ = c.time_s;
  s.steps_ = static_cast<long>(c.step);
}

Checkpoint checkpoint(const DemSystem& system) { return StateAccess::save(system); }

void restore(DemSystem& system, const Checkpoint& checkpoint) {
  StateAccess::load(system, checkpoint);
}

}  // namespace suffusion::dem
