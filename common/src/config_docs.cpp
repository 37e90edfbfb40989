#include "suffusion/common/config_docs.hpp"

#include <sstream>

#include "suffusion/common/format.hpp"

namespace suffusion::config {

namespace {

std::string show_default(const KeySpec& key) {
  if (!key.fallback) return key.required ? "required" : "optional";
  return std::visit(
      [](const auto& value) -> std::string {
        using T = std::decay_t<decltype(value)>;
        if constexpr (std::is_same_v<T, double>) return format_number(value);
        if constexpr (std::is_same_v<T, std::int64_t>) return std::to_string(value);
        if constexpr (std::is_same_v<T, bool>) return value ? "true" : "false";
        if constexpr (std::is_same_v<T, std::string>) return "\"" + value + "\"";
        if constexpr (std::is_same_v<T, std::vector<double>>) {
          std::string text = "[";
          for (double x : value) text += (text.size() > 1 ? ", " : "") + format_number(x);
          return text + "]";
        }
      },
      *key.fallback);
}

std::string show_accepted(const KeySpec& key) {
  if (!key.choices.empty()) {
    std::string text;
    for (const std::string& c : key.choices) text += (text.empty() ? "" : ", ") + ("`\"" + c + "\"`");
    return text;
  }
  if (key.kind == ValueKind::name) return "1 to 64 of: letters, digits, `.`, `_`, `-`";
  if (key.kind == ValueKind::text || key.kind == ValueKind::boolean) return "any";
  const std::string name = key.kind == ValueKind::real_list ? "x[k]" : "x";
  return key.range.describe(name, "-");
}

std::string escape(const std::string& text) {
  std::string out;
  for (char c : text) out += c == '|' ? std::string("\\|") : std::string(1, c);
  return out;
}

}  // namespace

std::string markdown_key_table(const SceneSchema& schema) {
  std::ostringstream out;
  out << "## Scene kind `" << schema.kind << "`\n\n" << schema.doc << "\n\n";
  out << "| key | type | unit | default | accepted | meaning |\n";
  out << "|---|---|---|---|---|---|\n";
  for (const KeySpec& key : schema.keys) {
    out << "| `" << key.path << "` | " << to_string(key.kind) << " | " << key.unit << " | "
        << escape(show_default(key)) << " | " << escape(show_accepted(key)) << " | "
        << escape(key.doc) << " |\n";
  }
  out << '\n';
  return out.str();
}

}  // namespace suffusion::config
