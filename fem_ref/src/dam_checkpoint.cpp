#include "suffusion/fem/dam_checkpoint.hpp"

#include <stdexcept>
#include <string>

namespace suffusion::fem {

namespace {

// Every field of the state once, with its dataset name (/checkpoint/reals or /integers).
template <class State, class Visit>
void for_each_field(State& s, Visit&& visit) {
  visit("fem.unknowns", s.unknowns);
  visit("fem.reference", s.reference);
  visit("fem.discharged_m2", s.discharged_m2);
  visit("fem.dt_s", s.dt_s);
  visit("fem.point_history", s.point_history);
  visit("fem.failed_points", s.failed_points);
}

void save(Checkpoint& c, const char* name, const Eigen::VectorXd& v) { c.reals[name].assign(v.data(), v.data() + v.size()); }
void save(Checkpoint& c, const char* name, const std::vector<double>& v) { c.reals[name] = v; }
void save(Checkpoint& c, const char* name, double x) { c.reals[name] = {x}; }
void save(Checkpoint& c, const char* name, std::int64_t n) { c.integers[name] = {n}; }

template <class Values>
const Values& stored(const std::map<std::string, Values>& fields, const char* name) {
  const auto found = fields.find(name);
  if (found == fields.end()) {
    throw std::invalid_argument(std::string("dam checkpoint: no field ") + name + " (a checkpoint of another scene kind?)");
  }
  return found->second;
}

template <class Values>
const typename Values::value_type& one(const Values& values, const char* name) {
  if (values.size() != 1) {
    throw std::invalid_argument(std::string("dam checkpoint: field ") + name + " has " + std::to_string(values.size()) +
                                " values; accepted 1");
  }
  return values.front();
}

void load(const Checkpoint& c, const char* name, Eigen::VectorXd& v) {
  const std::vector<double>& r = stored(c.reals, name);
  v = Eigen::Map<const Eigen::VectorXd>(r.data(), static_cast<Eigen::Index>(r.size()));
}
void load(const Checkpoint& c, const char* name, std::vector<double>& v) { v = stored(c.reals, name); }
void load(const Checkpoint& c, const char* name, double& x) { x = one(stored(c.reals, name), name); }
void load(const Checkpoint& c, const char* name, std::int64_t& n) { n = one(stored(c.integers, name), name); }

}  // namespace

Checkpoint dam_checkpoint(const DamRunState& state, std::int64_t step, double time_s) {
  Checkpoint c;
  c.step = step;
  c.time_s = time_s;
  for_each_field(state, [&c](const char* name, const auto& field) { save(c, name, field); });
  return c;
}

DamRunState dam_run_state(const Checkpoint& c) {
  DamRunState state;
  for_each_field(state, [&c](const char* name, auto& field) { load(c, name, field); });
  return state;
}

}  // namespace suffusion::fem
