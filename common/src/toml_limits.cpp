#include "toml_limits.hpp"

#include <vector>

namespace suffusion::config {

namespace {

// A scan of TOML text that knows where keys stand: at the start of a line outside brackets,
// in a table header, after `{` or `,` in an inline table; each runs to its `=` (or `]`).
class Scanner {
 public:
  explicit Scanner(std::string_view text) : text_(text) {}

  std::optional<LimitExceeded> run() {
    start_line();
    while (i_ < text_.size()) {
      const char c = text_[i_];
      if (c == '\n') {
        advance();
        start_line();
        continue;
      }
      if (c == '#') {
        while (i_ < text_.size() && text_[i_] != '\n') advance();
        continue;
      }
      if (c == '"' || c == '\'') {
        skip_string();
        line_start_ = false;
        continue;
      }
      if (c == ' ' || c == '\t' || c == '\r') {
        advance();
        continue;
      }
      if (auto problem = token(c)) return problem;
      line_start_ = false;
      advance();
    }
    return std::nullopt;
  }

 private:
  std::optional<LimitExceeded> token(char c) {
    if (line_start_ && brackets_.empty() && c == '[') {  // [table] or [[array of tables]]
      in_header_ = in_key_ = true;
      components_ = 1;
      if (i_ + 1 < text_.size() && text_[i_ + 1] == '[') advance();
      return std::nullopt;
    }
    if (in_key_) {
      if (c == '.' && ++components_ > max_key_components) {
        return LimitExceeded{here(), "a key or table header of more than " + std::to_string(max_key_components) +
                                         " dotted parts; at most " + std::to_string(max_key_components) +
                                         " are accepted"};
      }
      if (c == '=' || (in_header_ && c == ']')) in_key_ = in_header_ = false;
      if (c == ']' && i_ + 1 < text_.size() && text_[i_ + 1] == ']') advance();
      return std::nullopt;
    }
    if (c == '[' || c == '{') {
      brackets_.push_back(c);
      if (brackets_.size() > static_cast<std::size_t>(max_value_nesting)) {
        return LimitExceeded{here(), "arrays and inline tables nested more than " +
                                         std::to_string(max_value_nesting) + " deep; at most " +
                                         std::to_string(max_value_nesting) + " are accepted"};
      }
      if (c == '{') begin_key();
    } else if ((c == ']' || c == '}') && !brackets_.empty()) {
      brackets_.pop_back();
    } else if (c == ',' && !brackets_.empty() && brackets_.back() == '{') {
      begin_key();
    }
    return std::nullopt;
  }

  void start_line() {
    line_start_ = true;
    in_header_ = false;
    if (brackets_.empty()) begin_key();
  }
  void begin_key() {
    in_key_ = true;
    components_ = 1;
  }

  // Past a basic or literal string, one line or several; an unterminated one runs to the end
  // (the parser reports it).
  void skip_string() {
    const char quote = text_[i_];
    const std::string_view triple = quote == '"' ? "\"\"\"" : "'''";
    const bool multi_line = text_.substr(i_, 3) == triple;
    const std::size_t opening = multi_line ? 3 : 1;
    for (std::size_t k = 0; k < opening; ++k) advance();
    while (i_ < text_.size()) {
      const char c = text_[i_];
      if (c == '\\' && quote == '"') {
        advance();
        if (i_ < text_.size()) advance();
        continue;
      }
      if (c == '\n' && !multi_line) return;
      if (c == quote && (!multi_line || text_.substr(i_, 3) == triple)) {
        for (std::size_t k = 0; k < opening; ++k) advance();
        return;
      }
      advance();
    }
  }

  void advance() {
    if (text_[i_] == '\n') {
      ++line_;
      column_ = 1;
    } else {
      ++column_;
    }
    ++i_;
  }
  SourcePosition here() const { return {line_, column_}; }

  std::string_view text_;
  std::size_t i_ = 0;
  std::uint32_t line_ = 1, column_ = 1;
  std::vector<char> brackets_;
  bool line_start_ = true, in_key_ = true, in_header_ = false;
  int components_ = 1;
};

}  // namespace

std::optional<LimitExceeded> exceeded_toml_limit(std::string_view text) { return Scanner(text).run(); }

}  // namespace suffusion::config
