// Scene keys bound to members (scene_binding.hpp): every value type fills its member in SI, an
// optional key left out leaves its member alone, and a key bound to a member of another type
// is refused when the schema is built.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "suffusion/common/scene_binding.hpp"

namespace suffusion::config {
namespace {

struct Probe {
  std::string name;
  double length_m = -1.0;
  std::int64_t count = -1;
  bool enabled = false;
  std::vector<double> times_s;
  double optional_m = -7.0;
};

const std::vector<BoundKey<Probe>>& probe_keys() {
  using K = ValueKind;
  static const std::vector<BoundKey<Probe>> keys = {
      {{"kind", K::text, "-", 1.0, {}, true, {}, {"probe"}, "scene kind"}, by_hand},
      {{"name", K::text, "-", 1.0, {}, true, {}, {}, "name"}, &Probe::name},
      {{"size.length", K::real, "mm", 1e-3, 5.0, false, {}, {}, "length"}, &Probe::length_m},
      {{"count", K::integer, "-", 1.0, std::int64_t{3}, false, {}, {}, "count"}, &Probe::count},
      {{"enabled", K::boolean, "-", 1.0, true, false, {}, {}, "switch"}, &Probe::enabled},
      {{"times", K::real_list, "min", 60.0, std::vector<double>{1.0, 2.0}, false, {}, {}, "times"},
       &Probe::times_s},
      {{"size.optional", K::real, "m", 1.0, {}, false, {}, {}, "optional, no default"}, &Probe::optional_m},
  };
  return keys;
}

const SceneSchema& probe_schema() {
  static const SceneSchema schema{"probe", "test kind", key_specs(probe_keys()), {}};
  return schema;
}

Probe read(const std::string& text) {
  Probe probe;
  fill_members(parse_scene(text, "probe.toml", {&probe_schema()}), probe_keys(), probe);
  return probe;
}

TEST(SceneBinding, EveryValueTypeFillsItsMemberInSI) {
  const Probe p = read("kind = \"probe\"\nname = \"p\"\ncount = 9\nenabled = false\ntimes = [3, 4.5]\n"
                       "[size]\nlength = 250\noptional = 0.5\n");
  EXPECT_EQ(p.name, "p");
  EXPECT_DOUBLE_EQ(p.length_m, 0.25);
  EXPECT_EQ(p.count, 9);
  EXPECT_FALSE(p.enabled);
  EXPECT_EQ(p.times_s, (std::vector<double>{180.0, 270.0}));
  EXPECT_DOUBLE_EQ(p.optional_m, 0.5);
}

TEST(SceneBinding, DefaultsFillAndAnOptionalKeyLeftOutLeavesItsMember) {
  const Probe p = read("kind = \"probe\"\nname = \"p\"\n");
  EXPECT_DOUBLE_EQ(p.length_m, 0.005);
  EXPECT_EQ(p.count, 3);
  EXPECT_TRUE(p.enabled);
  EXPECT_EQ(p.times_s, (std::vector<double>{60.0, 120.0}));
  EXPECT_DOUBLE_EQ(p.optional_m, -7.0);
}

TEST(SceneBinding, AKeyBoundToAMemberOfAnotherTypeIsRefused) {
  const std::vector<BoundKey<Probe>> wrong = {
      {{"count", ValueKind::integer, "-", 1.0, std::int64_t{1}, false, {}, {}, "count"}, &Probe::length_m}};
  try {
    key_specs(wrong);
    FAIL() << "a key of kind integer bound to a double member was accepted";
  } catch (const std::logic_error& error) {
    EXPECT_NE(std::string(error.what()).find("scene key 'count' is of kind integer, bound to a member of another type"),
              std::string::npos) << error.what();
  }
}

}  // namespace
}  // namespace suffusion::config
