// Internal to dem_ref: the arrays of a checkpoint named once each. One list of fields (a name,
// the values a state S holds, S set from them, and how many it expects) drives both the save
// and the restore, so that the two read and write the same arrays in the same way.
#pragma once

#include <cstddef>
#include <cstdint>
#include <functional>
#include <map>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <variant>
#include <vector>

#include "suffusion/common/checkpoint.hpp"

namespace suffusion::dem::detail {

template <class S, class T>  // T: double or std::int64_t
struct Field {
  std::string name;
  std::function<std::vector<T>(const S&)> save;
  std::function<void(S&, const std::vector<T>&)> load;  // given the checked count
  // The count of values S expects and its rule in words ("3 per sphere"); none: any count.
  std::function<std::size_t(const S&)> count = {};
  std::string per = {};
  bool optional = false;  // absent from checkpoints written before it: S keeps its value
};

// A count of values that does not depend on the state.
template <class S>
std::function<std::size_t(const S&)> fixed(std::size_t count) {
  return [count](const S&) { return count; };
}

template <class S>
using Fields = std::vector<std::variant<Field<S, double>, Field<S, std::int64_t>>>;

template <class T, class C>  // C: Checkpoint or const Checkpoint
auto& arrays(C& checkpoint) {
  if constexpr (std::is_same_v<T, double>) {
    return checkpoint.reals;
  } else {
    return checkpoint.integers;
  }
}

// The array `name` of a checkpoint; throws std::runtime_error "`what`: missing ..." without it.
template <class T>
const std::vector<T>& array(const Checkpoint& checkpoint, const std::string& name, const std::string& what) {
  const auto& map = arrays<T>(checkpoint);
  const auto it = map.find(name);
  if (it == map.end()) {
    throw std::runtime_error(what + ": missing " + (std::is_same_v<T, double> ? "real" : "integer") + " array '" +
                             name + "'");
  }
  return it->second;
}

template <class S>
void save_fields(const Fields<S>& fields, const S& state, Checkpoint& checkpoint) {
  for (const auto& field : fields) {
    std::visit([&]<class T>(const Field<S, T>& f) { arrays<T>(checkpoint)[f.name] = f.save(state); }, field);
  }
}

// In list order, each array found and its count checked before it is loaded; throws
// std::runtime_error "`what`: ..." naming a missing array or one of another count.
template <class S>
void load_fields(const Fields<S>& fields, const Checkpoint& checkpoint, S& state, const std::string& what) {
  for (const auto& field : fields) {
    std::visit(
        [&]<class T>(const Field<S, T>& f) {
          if (f.optional && !arrays<T>(checkpoint).contains(f.name)) return;
          const std::vector<T>& values = array<T>(checkpoint, f.name, what);
          if (f.count && values.size() != f.count(state)) {
            throw std::runtime_error(what + ": array '" + f.name + "' has " + std::to_string(values.size()) +
                                     " values, expected " + std::to_string(f.count(state)) + " (" + f.per + ")");
          }
          f.load(state, values);
        },
        field);
  }
}

}  // namespace suffusion::dem::detail
