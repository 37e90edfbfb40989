#include "suffusion/monitor/line_source.hpp"

#include <fcntl.h>
#include <poll.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <cerrno>
#include <cmath>
#include <cstring>
#include <ctime>
#include <stdexcept>

#include "suffusion/common/format.hpp"
#include "suffusion/monitor/reading_parser.hpp"

namespace suffusion::monitor {

namespace {

std::atomic<bool> stop{false};
static_assert(std::atomic<bool>::is_always_lock_free, "request_stop() must be async-signal-safe");

constexpr std::size_t first_buffer_bytes = 4096;
// The most the buffer holds: an unfinished line of max_line_bytes and as much again to read into.
constexpr std::size_t most_buffer_bytes = 2 * max_line_bytes;

std::string file_name(const std::string& path) {
  return path == "-" ? std::string("standard input") : "readings file '" + printable(path) + "'";
}

// One wait; a signal ends it early, so that a stop request is seen at once.
void wait(double seconds) {
  const double whole_s = std::floor(seconds);
  const timespec span{static_cast<time_t>(whole_s), static_cast<long>((seconds - whole_s) * 1e9)};
  ::nanosleep(&span, nullptr);
}

int poll_ms(double poll_s) { return static_cast<int>(std::min(std::ceil(poll_s * 1e3), 3.6e6)); }  // at most 1 h

std::string system_error_text(const std::string& name, const char* what) {
  return name + ": " + what + " (" + std::strerror(errno) + ")";
}

}  // namespace

LineSource::LineSource(LineSourceSettings settings)
    : settings_(std::move(settings)), name_(file_name(settings_.path)), buffer_(first_buffer_bytes, '\0'),
      last_line_(std::chrono::steady_clock::now()) {
  if (!(settings_.poll_s > 0.0) || !std::isfinite(settings_.poll_s)) {
    throw std::invalid_argument("LineSource: poll_s = " + format_number(settings_.poll_s) +
                                " s; accepted: a finite wait above 0");
  }
  if (!(settings_.idle_stop_s >= 0.0)) {
    throw std::invalid_argument("LineSource: idle_stop_s = " + format_number(settings_.idle_stop_s) +
                                " s; accepted: 0 or more (INFINITY: never)");
  }
  fd_ = settings_.path == "-" ? STDIN_FILENO : ::open(settings_.path.c_str(), O_RDONLY | O_CLOEXEC);
  if (fd_ < 0) {
    throw std::runtime_error(system_error_text(name_, "cannot be opened") +
                             "; accepted: a readable file, or - for standard input");
  }
  struct stat status {};
  if (::fstat(fd_, &status) == 0 && S_ISDIR(status.st_mode)) {
    ::close(fd_);
    throw std::runtime_error(name_ + ": is a directory; accepted: a readable file, or - for standard input");
  }
  regular_ = S_ISREG(status.st_mode);
}

LineSource::~LineSource() {
  if (fd_ != STDIN_FILENO) ::close(fd_);
}

void LineSource::request_stop() { stop.store(true); }
bool LineSource::stop_requested() { return stop.load(); }
void LineSource::clear_stop_request() { stop.store(false); }

std::optional<std::string_view> LineSource::next() {
  for (;;) {
    const auto* newline = static_cast<const char*>(std::memchr(buffer_.data() + scanned_, '\n', end_ - scanned_));
    if (newline != nullptr) {
      const auto at = static_cast<std::size_t>(newline - buffer_.data());
      const std::size_t begin = begin_;
      begin_ = scanned_ = at + 1;
      if (!cutting_) return give(begin, at);
      cutting_ = false;  // the end of a line cut before
      continue;
    }
    scanned_ = end_;
    if (cutting_) {
      begin_ = scanned_ = end_;
    } else if (end_ - begin_ > max_line_bytes) {
      cutting_ = true;
      const std::size_t begin = begin_;
      begin_ = scanned_ = end_;
      return give(begin, end_);
    }
    const More more = read_more();
    if (more == More::read) continue;
    // A last line without a newline counts at the end of the input; a followed file's is still
    // being written, and one that stopped waiting may yet be finished.
    if (more == More::stopped || cutting_ || begin_ == end_ || (settings_.follow && regular_)) return std::nullopt;
    const std::size_t begin = begin_;
    begin_ = scanned_ = end_;
    return give(begin, end_);
  }
}

// A line over max_line_bytes is given cut to one byte more, whether its end is in the buffer yet
// or not.
std::string_view LineSource::give(std::size_t begin, std::size_t end) {
  ++line_number_;
  last_line_ = std::chrono::steady_clock::now();
  return {buffer_.data() + begin, std::min(end - begin, max_line_bytes + 1)};
}

LineSource::More LineSource::read_more() {
  if (begin_ > 0) {  // the lines given make room
    std::memmove(buffer_.data(), buffer_.data() + begin_, end_ - begin_);
    end_ -= begin_;
    scanned_ -= begin_;
    begin_ = 0;
  }
  if (end_ == buffer_.size()) buffer_.resize(std::min(2 * buffer_.size(), most_buffer_bytes));
  for (;;) {
    const double idle_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - last_line_).count();
    const bool idle = settings_.follow && idle_s >= settings_.idle_stop_s;
    if (!regular_) {  // a pipe or terminal: wait for bytes, looking at the stop request every poll_s
      pollfd readable{fd_, POLLIN, 0};
      const int ready = ::poll(&readable, 1, poll_ms(settings_.poll_s));
      if (ready < 0 && errno != EINTR) throw std::runtime_error(system_error_text(name_, "cannot be polled"));
      if (ready <= 0) {
        if (stop_requested() || idle) return More::stopped;
        continue;
      }
    }
    const ssize_t n = ::read(fd_, buffer_.data() + end_, buffer_.size() - end_);
    if (n > 0) {
      end_ += static_cast<std::size_t>(n);
      offset_ += n;
      return More::read;
    }
    if (n < 0 && errno == EINTR) continue;
    if (n < 0) throw std::runtime_error(system_error_text(name_, "cannot be read"));
    if (!settings_.follow || !regular_) return More::end;
    if (restarted()) continue;
    if (stop_requested() || idle) return More::stopped;
    wait(std::min(settings_.poll_s, settings_.idle_stop_s - idle_s));
  }
}

bool LineSource::restarted() {
  struct stat open_file {};
  if (::fstat(fd_, &open_file) != 0) return false;
  bool restart = open_file.st_size < offset_;  // truncated: the same file from its start
  if (restart) {
    ::lseek(fd_, 0, SEEK_SET);
  } else if (settings_.path != "-") {  // rotated: another file under the name
    struct stat named {};
    if (::stat(settings_.path.c_str(), &named) == 0 &&
        (named.st_ino != open_file.st_ino || named.st_dev != open_file.st_dev)) {
      const int fd = ::open(settings_.path.c_str(), O_RDONLY | O_CLOEXEC);
      restart = fd >= 0;
      if (restart) {
        ::close(fd_);
        fd_ = fd;
      }
    }
  }
  if (!restart) return false;
  offset_ = 0;
  begin_ = end_ = scanned_ = 0;  // an unfinished line of the old contents is dropped
  cutting_ = false;
  ++truncations_;
  return true;
}

}  // namespace suffusion::monitor
