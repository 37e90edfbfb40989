// Declarative schema of a scene file: every key once, with its type, unit, default and range.
//
// A schema is data: the loader validates a TOML file against it, `suffusion keys` prints it,
// and configs/README.md is generated from it, so a key's documentation cannot drift from the
// check that enforces it.
#pragma once

#include <cstdint>
#include <functional>
#include <limits>
#include <optional>
#include <string>
#include <variant>
#include <vector>

namespace suffusion::config {

// `name`: a text that becomes part of a file name (a run file, a catalogue): 1 to 64 letters,
// digits, '.', '_' and '-', not "." or "..", so that no name reaches outside its folder.
enum class ValueKind { real, integer, boolean, text, real_list, name };

// Whether `name` is accepted as a ValueKind::name.
bool is_file_name(const std::string& name);

// A key's value after loading; reals and real lists are already in SI.
using Value = std::variant<double, std::int64_t, bool, std::string, std::vector<double>>;

// Closed or open bounds on a number (for a real list: on each element), in file units.
struct Range {
  double min = -std::numeric_limits<double>::infinity();
  double max = std::numeric_limits<double>::infinity();
  bool min_inclusive = true;
  bool max_inclusive = true;

  bool contains(double x) const;
  std::string describe(const std::string& key, const std::string& unit) const;
};

// The ranges scene schemas declare most.
inline Range closed(double min, double max) { return {min, max, true, true}; }
inline Range open(double min, double max) { return {min, max, false, false}; }
inline Range left_open(double min, double max) { return {min, max, false, true}; }

struct KeySpec {
  std::string path;            // dotted: "stress.confining"
  ValueKind kind = ValueKind::real;
  std::string unit = "-";      // unit of the value in the file ("-": dimensionless)
  double to_si = 1.0;          // SI value = file value * to_si
  std::optional<Value> fallback;  // default, in file units
  bool required = false;          // no default and must be given; without either, optional
  Range range;
  std::vector<std::string> choices;  // accepted texts (text keys); empty: any text
  std::string doc;
};

class SceneTable;
struct Diagnostic;

// Checks across keys (one key only makes sense with another, a list must increase, ...).
// It appends a Diagnostic for each problem found.
using CrossCheck = std::function<void(const SceneTable&, std::vector<Diagnostic>&)>;

struct SceneSchema {
  std::string kind;  // the value of the top-level `kind` key that selects this schema
  std::string doc;
  std::vector<KeySpec> keys;
  CrossCheck cross_check;

  const KeySpec* find(const std::string& path) const;
};

std::string to_string(ValueKind kind);

}  // namespace suffusion::config
