#include "suffusion/common/config.hpp"

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>
#include <tuple>

#include <toml++/toml.h>

#include "suffusion/common/format.hpp"
#include "toml_limits.hpp"

namespace suffusion::config {

namespace {

SourcePosition position_of(const toml::source_region& region) {
  return {region.begin.line, region.begin.column};
}

std::string quoted(const std::string& s) { return "\"" + s + "\""; }

std::string join_quoted(const std::vector<std::string>& items) {
  std::string text;
  for (const std::string& item : items) text += (text.empty() ? "" : ", ") + quoted(item);
  return text;
}

// The value as it reads in a message: 50 kPa, "text", true, [1, 2].
std::string show(const toml::node& node) {
  std::ostringstream out;
  if (const auto* s = node.as_string()) return quoted(s->get());
  if (node.is_table()) return "a table";
  node.visit([&out](const auto& n) { out << n; });
  return out.str();
}

std::string with_unit(const std::string& value, const KeySpec& key) {
  return key.unit == "-" ? value : value + " " + key.unit;
}

std::string kind_article(const toml::node& node) {
  switch (node.type()) {
    case toml::node_type::string: return "a string";
    case toml::node_type::integer: return "an integer";
    case toml::node_type::floating_point: return "a real number";
    case toml::node_type::boolean: return "a boolean";
    case toml::node_type::array: return "an array";
    case toml::node_type::table: return "a table";
    default: return "a date or time";
  }
}

std::size_t edit_distance(const std::string& a, const std::string& b) {
  std::vector<std::size_t> row(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) row[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    std::size_t diagonal = row[0];
    row[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const std::size_t above = row[j];
      row[j] = std::min({row[j] + 1, row[j - 1] + 1, diagonal + (a[i - 1] != b[j - 1])});
      diagonal = above;
    }
  }
  return row[b.size()];
}

std::string parent_of(const std::string& path) {
  const auto dot = path.rfind('.');
  return dot == std::string::npos ? "" : path.substr(0, dot);
}

std::string leaf_of(const std::string& path) {
  const auto dot = path.rfind('.');
  return dot == std::string::npos ? path : path.substr(dot + 1);
}

bool is_table_path(const SceneSchema& schema, const std::string& path) {
  return std::any_of(schema.keys.begin(), schema.keys.end(), [&](const KeySpec& key) {
    return key.path.rfind(path + ".", 0) == 0;
  });
}

std::string unknown_key_message(const SceneSchema& schema, const std::string& path) {
  std::string message = "unknown key '" + path + "'";
  const KeySpec* closest = nullptr;
  std::size_t best = 4;  // suggest only near misses
  for (const KeySpec& key : schema.keys) {
    const std::size_t d = std::min(edit_distance(path, key.path),
                                   leaf_of(path) == leaf_of(key.path) ? 0 : std::string::npos);
    if (d < best) best = d, closest = &key;
  }
  if (closest) message += "; did you mean '" + closest->path + "'?";
  const std::string parent = parent_of(path);
  std::set<std::string> siblings;
  for (const KeySpec& key : schema.keys) {
    if (parent_of(key.path) == parent) siblings.insert(leaf_of(key.path));
    else if (parent.empty()) siblings.insert("[" + key.path.substr(0, key.path.find('.')) + "]");
  }
  message += " accepted in " + (parent.empty() ? std::string("the top level") : "[" + parent + "]") +
             ":";
  for (const std::string& s : siblings) message += " " + s;
  return message;
}

std::string unknown_table_message(const SceneSchema& schema, const std::string& path) {
  std::set<std::string> tables;
  for (const KeySpec& key : schema.keys) {
    for (std::string p = parent_of(key.path); !p.empty(); p = parent_of(p)) tables.insert(p);
  }
  std::string message = "unknown table [" + path + "]";
  for (const std::string& table : tables) {
    if (edit_distance(path, table) <= 2) {
      message += "; did you mean [" + table + "]?";
      break;
    }
  }
  message += " accepted tables:";
  for (const std::string& table : tables) message += " [" + table + "]";
  return message;
}

// Problems listed per file; past them, only their count.
constexpr std::size_t max_diagnostics = 50;

class Validator {
 public:
  Validator(const SceneSchema& schema, SceneTable& table, std::vector<Diagnostic>& diagnostics)
      : schema_(schema), table_(table), diagnostics_(diagnostics) {}

  void walk(const toml::table& toml_table, const std::string& prefix) {
    for (auto&& [toml_key, node] : toml_table) {
      const std::string path = prefix.empty() ? std::string(toml_key.str())
                                              : prefix + "." + std::string(toml_key.str());
      seen_.insert(path);
      const SourcePosition where = position_of(toml_key.source());
      const bool known_table = is_table_path(schema_, path);
      if (const KeySpec* key = schema_.find(path)) {
        check_value(*key, node, where);
      } else if (known_table && node.is_table()) {
        walk(*node.as_table(), path);
      } else if (full()) {
        ++unreported_;  // not even the message is built: a file of unknown keys costs no more
      } else if (known_table) {
        report(where, path, "'" + path + "' = " + show(node) + ": expected a table [" + path +
                                "], got " + kind_article(node));
      } else if (node.is_table()) {
        report(where, path, unknown_table_message(schema_, path));
      } else {
        report(where, path, unknown_key_message(schema_, path));
      }
    }
  }

  std::size_t unreported() const { return unreported_; }

  void fill_defaults() {
    for (const KeySpec& key : schema_.keys) {
      if (seen_.count(key.path)) continue;
      if (key.fallback) {
        table_.set(key.path, {to_si(key, *key.fallback), {}, false});
      } else if (key.required) {
        report({}, key.path, "missing required key '" + key.path + "' (" + to_string(key.kind) +
                                 (key.unit == "-" ? "" : ", " + key.unit) + "): " + key.doc);
      }
    }
  }

 private:
  static Value to_si(const KeySpec& key, Value value) {
    if (auto* x = std::get_if<double>(&value)) *x *= key.to_si;
    if (auto* xs = std::get_if<std::vector<double>>(&value)) {
      for (double& x : *xs) x *= key.to_si;
    }
    return value;
  }

  bool full() const { return diagnostics_.size() >= max_diagnostics; }

  void report(SourcePosition where, const std::string& key, std::string message) {
    if (full()) {
      ++unreported_;
      return;
    }
    diagnostics_.push_back({table_.file(), where, key, std::move(message)});
  }

  void wrong_type(const KeySpec& key, const toml::node& node, SourcePosition where,
                  const std::string& element = "") {
    report(where, key.path,
           "key '" + key.path + element + "' = " + show(node) + ": expected " +
               (key.kind == ValueKind::integer ? "an " : "a ") +
               to_string(element.empty() ? key.kind : ValueKind::real) +
               (key.unit == "-" ? "" : " in " + key.unit) + ", got " + kind_article(node));
  }

  // A number from a real-valued node (integers are accepted as reals).
  static std::optional<double> number(const toml::node& node) {
    if (const auto* f = node.as_floating_point()) return f->get();
    if (const auto* i = node.as_integer()) return static_cast<double>(i->get());
    return std::nullopt;
  }

  bool in_range(const KeySpec& key, double x, const std::string& element, SourcePosition where) {
    const std::string given = "key '" + key.path + element + "' = " + with_unit(format_number(x), key);
    if (!key.range.contains(x)) {
      const std::string name = key.path + (element.empty() ? "" : "[k]");
      report(where, key.path,
             given + (std::isfinite(x) ? ": out of range" : ": not a finite number") +
                 "; accepted: " + key.range.describe(name, key.unit));
      return false;
    }
    if (!std::isfinite(x * key.to_si)) {
      report(where, key.path, given + ": too large to hold in SI");
      return false;
    }
    return true;
  }

  void check_value(const KeySpec& key, const toml::node& node, SourcePosition where) {
    switch (key.kind) {
      case ValueKind::real: {
        const auto x = number(node);
        if (!x) return wrong_type(key, node, where);
        if (in_range(key, *x, "", where)) table_.set(key.path, {to_si(key, *x), where, true});
        return;
      }
      case ValueKind::integer: {
        const auto* i = node.as_integer();
        if (!i) return wrong_type(key, node, where);
        if (in_range(key, static_cast<double>(i->get()), "", where)) {
          table_.set(key.path, {std::int64_t{i->get()}, where, true});
        }
        return;
      }
      case ValueKind::boolean: {
        const auto* b = node.as_boolean();
        if (!b) return wrong_type(key, node, where);
        table_.set(key.path, {b->get(), where, true});
        return;
      }
      case ValueKind::text:
      case ValueKind::name: {
        const auto* s = node.as_string();
        if (!s) return wrong_type(key, node, where);
        const std::string& value = s->get();
        if (key.kind == ValueKind::name && !is_file_name(value)) {
          return report(where, key.path,
                        "key '" + key.path + "' = " + quoted(value) +
                            ": use 1 to 64 letters, digits, '.', '_' and '-' (the name becomes a file name)");
        }
        if (!key.choices.empty() &&
            std::find(key.choices.begin(), key.choices.end(), value) == key.choices.end()) {
          return report(where, key.path,
                        "key '" + key.path + "' = " + quoted(value) +
                            ": not an accepted value; accepted: " + join_quoted(key.choices));
        }
        table_.set(key.path, {value, where, true});
        return;
      }
      case ValueKind::real_list: {
        const auto* array = node.as_array();
        if (!array) return wrong_type(key, node, where);
        std::vector<double> values;
        bool ok = true;
        for (std::size_t k = 0; k < array->size(); ++k) {
          const toml::node& element = *array->get(k);
          const std::string index = "[" + std::to_string(k) + "]";
          const SourcePosition element_where = position_of(element.source());
          const auto x = number(element);
          if (!x) {
            wrong_type(key, element, element_where, index);
            ok = false;
          } else if (!in_range(key, *x, index, element_where)) {
            ok = false;
          } else {
            values.push_back(*x);
          }
        }
        if (ok) table_.set(key.path, {to_si(key, values), where, true});
        return;
      }
    }
  }

  const SceneSchema& schema_;
  SceneTable& table_;
  std::vector<Diagnostic>& diagnostics_;
  std::set<std::string> seen_;
  std::size_t unreported_ = 0;
};

const SceneSchema* select_schema(const toml::table& root, const std::string& file,
                                 const SchemaRegistry& registry, std::vector<Diagnostic>& diagnostics) {
  std::vector<std::string> kinds;
  for (const SceneSchema* schema : registry.schemas()) kinds.push_back(schema->kind);
  const toml::node* node = root.get("kind");
  if (!node) {
    diagnostics.push_back(
        {file, {1, 1}, "kind", "missing required key 'kind'; accepted: " + join_quoted(kinds)});
    return nullptr;
  }
  const SourcePosition where = position_of(node->source());
  const auto* text = node->as_string();
  if (text) {
    if (const SceneSchema* schema = registry.find(text->get())) return schema;
  }
  diagnostics.push_back({file, where, "kind",
                         "key 'kind' = " + show(*node) + ": unknown scene kind; accepted: " +
                             join_quoted(kinds)});
  return nullptr;
}

}  // namespace

std::string Diagnostic::format() const {
  std::string text = printable(file);
  if (where.line > 0) text += ":" + std::to_string(where.line) + ":" + std::to_string(where.column);
  return text + ": " + printable(message);
}

namespace {
std::string join_diagnostics(const std::vector<Diagnostic>& diagnostics) {
  std::string text;
  for (const Diagnostic& d : diagnostics) text += (text.empty() ? "" : "\n") + d.format();
  return text;
}
}  // namespace

ConfigError::ConfigError(std::vector<Diagnostic> diagnostics)
    : std::runtime_error(join_diagnostics(diagnostics)), diagnostics_(std::move(diagnostics)) {}

SceneTable::SceneTable(std::string file, std::string text, const SceneSchema& schema)
    : file_(std::move(file)), text_(std::move(text)), schema_(&schema) {}

const SceneTable::Entry& SceneTable::entry(const std::string& path) const {
  const auto it = entries_.find(path);
  if (it == entries_.end()) {
    throw std::logic_error("scene key '" + path + "' is not set (not in the '" + schema_->kind +
                           "' schema, or optional and not given)");
  }
  return it->second;
}

namespace {
template <class T>
const T& get_as(const SceneTable::Entry& entry, const std::string& path) {
  if (const T* value = std::get_if<T>(&entry.value)) return *value;
  throw std::logic_error("scene key '" + path + "' read as the wrong type");
}
}  // namespace

double SceneTable::real(const std::string& path) const { return get_as<double>(entry(path), path); }
std::int64_t SceneTable::integer(const std::string& path) const {
  return get_as<std::int64_t>(entry(path), path);
}
bool SceneTable::boolean(const std::string& path) const { return get_as<bool>(entry(path), path); }
const std::string& SceneTable::text(const std::string& path) const {
  return get_as<std::string>(entry(path), path);
}
const std::vector<double>& SceneTable::reals(const std::string& path) const {
  return get_as<std::vector<double>>(entry(path), path);
}

std::string SceneTable::beside_file(const std::string& path) const {
  const std::filesystem::path p(path);
  return p.is_absolute() ? p.string() : (std::filesystem::path(file_).parent_path() / p).string();
}

bool SceneTable::given(const std::string& path) const {
  const auto it = entries_.find(path);
  return it != entries_.end() && it->second.given;
}

SourcePosition SceneTable::where(const std::string& path) const {
  const auto it = entries_.find(path);
  return it == entries_.end() ? SourcePosition{} : it->second.where;
}

Diagnostic SceneTable::diagnose(const std::string& path, std::string message) const {
  return {file_, where(path), path, std::move(message)};
}

void SceneTable::set(const std::string& path, Entry entry) { entries_[path] = std::move(entry); }

SchemaRegistry::SchemaRegistry(std::initializer_list<const SceneSchema*> schemas) {
  for (const SceneSchema* schema : schemas) add(*schema);
}

void SchemaRegistry::add(const SceneSchema& schema) {
  if (find(schema.kind)) throw std::logic_error("two scene schemas of kind '" + schema.kind + "'");
  schemas_.push_back(&schema);
}

const SceneSchema* SchemaRegistry::find(const std::string& kind) const {
  for (const SceneSchema* schema : schemas_) {
    if (schema->kind == kind) return schema;
  }
  return nullptr;
}

SceneTable parse_scene(const std::string& text, const std::string& file, const SchemaRegistry& kinds) {
  if (text.size() > max_scene_bytes) {
    throw ConfigError({{file, {}, "", "the text is " + std::to_string(text.size()) + " bytes; TOML files are at most " +
                                          std::to_string(max_scene_bytes) + " bytes (1 MiB)"}});
  }
  if (const auto limit = exceeded_toml_limit(text)) throw ConfigError({{file, limit->where, "", limit->message}});
  toml::table root;
  try {
    root = toml::parse(text, file);
  } catch (const toml::parse_error& error) {
    throw ConfigError({{file, position_of(error.source()), "",
                        "TOML syntax error: " + std::string(error.description())}});
  }
  std::vector<Diagnostic> diagnostics;
  const SceneSchema* schema = select_schema(root, file, kinds, diagnostics);
  if (!schema) throw ConfigError(std::move(diagnostics));

  SceneTable table(file, text, *schema);
  Validator validator(*schema, table, diagnostics);
  validator.walk(root, "");
  validator.fill_defaults();
  if (diagnostics.empty() && schema->cross_check) schema->cross_check(table, diagnostics);
  if (!diagnostics.empty()) {
    std::stable_sort(diagnostics.begin(), diagnostics.end(),
                     [](const Diagnostic& a, const Diagnostic& b) {
                       return std::tie(a.where.line, a.where.column) <
                              std::tie(b.where.line, b.where.column);
                     });
    if (validator.unreported() > 0) {
      diagnostics.push_back({file, {}, "", "and " + std::to_string(validator.unreported()) +
                                               " more problems (the first " + std::to_string(max_diagnostics) +
                                               " are shown)"});
    }
    throw ConfigError(std::move(diagnostics));
  }
  return table;
}

SceneTable load_scene(const std::string& path, const SchemaRegistry& kinds) {
  auto refuse = [&](const std::string& why) { return ConfigError({{path, {}, "", why}}); };
  std::error_code error;
  const std::filesystem::file_status status = std::filesystem::status(path, error);
  if (status.type() == std::filesystem::file_type::not_found) throw refuse("no such file");
  if (status.type() == std::filesystem::file_type::directory) {
    throw refuse("is a directory; a TOML file is expected");
  }
  if (!error && status.type() != std::filesystem::file_type::regular) {
    throw refuse("is not a regular file (a device, pipe or socket); a TOML file is expected");
  }
  std::ifstream in(path, std::ios::binary);
  if (!in) throw refuse("cannot read the file: " + std::string(std::strerror(errno)));
  // At most one byte past the limit is read, whatever the file grows to meanwhile.
  std::string text(max_scene_bytes + 1, '\0');
  in.read(text.data(), static_cast<std::streamsize>(text.size()));
  text.resize(static_cast<std::size_t>(in.gcount()));
  if (text.size() > max_scene_bytes) {
    throw refuse("is larger than " + std::to_string(max_scene_bytes) + " bytes (1 MiB), the largest TOML file accepted");
  }
  return parse_scene(text, path, kinds);
}

}  // namespace suffusion::config
