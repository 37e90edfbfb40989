// Loading and validating scene files (TOML) against their schema.
//
// The whole file is checked before any work starts, and every problem found is reported at
// once: "FILE:LINE:COLUMN: key 'stress.confining' = -5 kPa: out of range; accepted: ...".
#pragma once

#include <cstdint>
#include <initializer_list>
#include <map>
#include <stdexcept>
#include <string>
#include <vector>

#include "suffusion/common/config_schema.hpp"

namespace suffusion::config {

struct SourcePosition {
  std::uint32_t line = 0;    // 1-based; 0: not in the file (a default, or a missing key)
  std::uint32_t column = 0;  // 1-based
};

struct Diagnostic {
  std::string file;
  SourcePosition where;
  std::string key;      // dotted path, empty for file-level problems
  std::string message;  // what was wrong and what is accepted

  std::string format() const;
};

// Thrown when a scene file fails validation; what() lists every diagnostic, one per line.
class ConfigError : public std::runtime_error {
 public:
  explicit ConfigError(std::vector<Diagnostic> diagnostics);
  const std::vector<Diagnostic>& diagnostics() const { return diagnostics_; }

 private:
  std::vector<Diagnostic> diagnostics_;
};

// The validated keys of one scene, in SI, with where each came from.
class SceneTable {
 public:
  struct Entry {
    Value value;
    SourcePosition where;
    bool given = false;  // false: the schema's default
  };

  SceneTable(std::string file, std::string text, const SceneSchema& schema);

  const std::string& file() const { return file_; }
  const std::string& text() const { return text_; }  // the scene file, verbatim
  const SceneSchema& schema() const { return *schema_; }

  double real(const std::string& path) const;
  std::int64_t integer(const std::string& path) const;
  bool boolean(const std::string& path) const;
  const std::string& text(const std::string& path) const;
  const std::vector<double>& reals(const std::string& path) const;

  bool given(const std::string& path) const;  // set in the file (not defaulted)
  // A path a key of this file gives: relative to the file's folder unless absolute.
  std::string beside_file(const std::string& path) const;
  SourcePosition where(const std::string& path) const;

  // A diagnostic about a key of this table, positioned where the key stands in the file.
  Diagnostic diagnose(const std::string& path, std::string message) const;

  void set(const std::string& path, Entry entry);

 private:
  const Entry& entry(const std::string& path) const;

  std::string file_;
  std::string text_;
  const SceneSchema* schema_;
  std::map<std::string, Entry> entries_;
};

// The scene kinds a program reads, each selected by a file's top-level `kind` key. The config
// engine knows no kind of its own: each solver declares its schemas, and a program adds those
// it runs.
class SchemaRegistry {
 public:
  SchemaRegistry() = default;
  SchemaRegistry(std::initializer_list<const SceneSchema*> schemas);

  // std::logic_error when another schema already has this kind.
  void add(const SceneSchema& schema);
  const SceneSchema* find(const std::string& kind) const;  // nullptr: no such kind
  const std::vector<const SceneSchema*>& schemas() const { return schemas_; }

 private:
  std::vector<const SceneSchema*> schemas_;
};

// Parses and validates TOML text against the schema of its kind; `file` names it in messages.
// Throws ConfigError.
SceneTable parse_scene(const std::string& text, const std::string& file, const SchemaRegistry& kinds);

// Reads and validates a scene file. Throws ConfigError (also for an unreadable file).
SceneTable load_scene(const std::string& path, const SchemaRegistry& kinds);

}  // namespace suffusion::config
