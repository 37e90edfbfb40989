// Scene keys bound to the members they fill. A scene kind lists each key once, with its spec
// and the member of its scene struct that holds the value (in SI); the schema's key list and
// the reading of a validated table into the struct both come from that list, so a key cannot
// be declared in one and forgotten in the other.
#pragma once

#include <cstdint>
#include <stdexcept>
#include <string>
#include <variant>
#include <vector>

#include "suffusion/common/config.hpp"

namespace suffusion::config {

template <class Scene>
struct BoundKey {
  // What the key fills: nothing (a key the scene reads by hand: `kind`, or one whose value is
  // derived), or a member of the type of the key's ValueKind.
  using Member = std::variant<std::monostate, double Scene::*, std::int64_t Scene::*, bool Scene::*,
                              std::string Scene::*, std::vector<double> Scene::*>;
  KeySpec spec;
  Member member;
};

// The member of a key the scene reads by hand.
inline constexpr std::monostate by_hand{};

namespace detail {
// The ValueKind each member type holds, in the order of BoundKey::Member past monostate.
inline constexpr ValueKind bound_kinds[] = {ValueKind::real, ValueKind::integer, ValueKind::boolean,
                                            ValueKind::text, ValueKind::real_list};
}  // namespace detail

// The specs of `keys`, for a SceneSchema. std::logic_error when a key is bound to a member of
// another type than its kind (a declaration error, found the first time the schema is built).
template <class Scene>
std::vector<KeySpec> key_specs(const std::vector<BoundKey<Scene>>& keys) {
  std::vector<KeySpec> specs;
  specs.reserve(keys.size());
  for (const BoundKey<Scene>& key : keys) {
    const std::size_t alternative = key.member.index();
    const ValueKind kind = key.spec.kind == ValueKind::name ? ValueKind::text : key.spec.kind;
    if (alternative != 0 && detail::bound_kinds[alternative - 1] != kind) {
      throw std::logic_error("scene key '" + key.spec.path + "' is of kind " + to_string(key.spec.kind) + ","
                             " bound to a member of another type");
    }
    specs.push_back(key.spec);
  }
  return specs;
}

// Sets each bound member of `scene` whose key has a value in `table` (given, or defaulted); an
// optional key left out leaves its member as it was.
template <class Scene>
void fill_members(const SceneTable& table, const std::vector<BoundKey<Scene>>& keys, Scene& scene) {
  for (const BoundKey<Scene>& key : keys) {
    const std::string& path = key.spec.path;
    if (!key.spec.required && !key.spec.fallback && !table.given(path)) continue;
    if (auto m = std::get_if<double Scene::*>(&key.member)) scene.** m = table.real(path);
    if (auto m = std::get_if<std::int64_t Scene::*>(&key.member)) scene.** m = table.integer(path);
    if (auto m = std::get_if<bool Scene::*>(&key.member)) scene.** m = table.boolean(path);
    if (auto m = std::get_if<std::string Scene::*>(&key.member)) scene.** m = table.text(path);
    if (auto m = std::get_if<std::vector<double> Scene::*>(&key.member))
      scene.** m = table.reals(path);
  }
}

}  // namespace suffusion::config
