// Where the lines of readings come from: a file read to its end, a file followed as a logger
// appends to it (tail -F: reopened from its start when truncated or rotated), or standard input.
// One buffer serves every line; it grows only for a line longer than any before.
#pragma once

#include <chrono>
#include <cmath>
#include <cstddef>
#include <optional>
#include <string>
#include <string_view>
#include <sys/types.h>

namespace suffusion::monitor {

struct LineSourceSettings {
  std::string path;               // "-" = standard input
  bool follow = false;            // at the end of a regular file, wait for more
  double poll_s = 0.2;            // the wait between looks at a followed file or a quiet pipe
  double idle_stop_s = INFINITY;  // following: stop after this long with no new line
};

class LineSource {
 public:
  // Throws std::runtime_error naming the file when it cannot be opened or is a directory, and
  // std::invalid_argument for poll_s not in (0, inf) or idle_stop_s negative or NaN.
  explicit LineSource(LineSourceSettings settings);
  ~LineSource();
  LineSource(const LineSource&) = delete;
  LineSource& operator=(const LineSource&) = delete;

  // The next complete line, without its newline (valid until the next call), or nullopt at the
  // end: the end of the file, or of a pipe when its writer closes it; when following a file,
  // once idle_stop_s has passed with no new line. Any wait ends when stop_requested(). A last
  // line without a newline counts at the end, except in a followed file, where it waits for its
  // newline. A line longer than max_line_bytes comes cut to max_line_bytes + 1 bytes (which the
  // parser refuses as too long), the rest dropped, so that no line takes memory without bound.
  // Throws std::runtime_error naming the file when a read fails.
  std::optional<std::string_view> next();

  // For SIGINT and SIGTERM handlers: async-signal-safe (a lock-free atomic).
  static void request_stop();
  static bool stop_requested();
  static void clear_stop_request();  // before reading again after a stop (and between tests)

  std::size_t line_number() const { return line_number_; }  // of the last line given, from 1
  std::size_t truncations() const { return truncations_; }  // times a followed file restarted

 private:
  enum class More { read, end, stopped };  // stopped: by idle_stop_s or a stop request
  More read_more();
  bool restarted();  // reopened from the start when the followed file shrank or was replaced
  std::string_view give(std::size_t begin, std::size_t end);

  LineSourceSettings settings_;
  std::string name_;  // the file, for messages
  int fd_ = -1;
  bool regular_ = false;
  std::string buffer_;
  std::size_t begin_ = 0, end_ = 0;  // the bytes of buffer_ not given yet
  std::size_t scanned_ = 0;          // [begin_, scanned_) holds no newline
  bool cutting_ = false;             // dropping the rest of a line too long
  off_t offset_ = 0;                 // bytes read from the file since it was opened or restarted
  std::size_t line_number_ = 0, truncations_ = 0;
  std::chrono::steady_clock::time_point last_line_;
};

}  // namespace suffusion::monitor
