#include "suffusion/common/progress.hpp"

#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <ostream>

#include "suffusion/common/format.hpp"

namespace suffusion {

namespace {
double steady_seconds() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch())
      .count();
}
constexpr double bar_redraw_s = 0.2;  // a terminal bar redraws at most five times a second
constexpr int bar_width = 30;
constexpr double eta_min_fraction = 0.01;  // before 1 % is done, a rate says little

// Counts as whole numbers ("3000000"), other amounts as shortest round-trip text.
std::string amount(double x) {
  if (x == std::floor(x) && std::fabs(x) < 1e15) return std::to_string(static_cast<long long>(x));
  return format_number(x);
}
}  // namespace

ProgressStyle progress_style_for_stderr(bool quiet) {
  if (quiet) return ProgressStyle::quiet;
  return ::isatty(STDERR_FILENO) ? ProgressStyle::bar : ProgressStyle::lines;
}

Progress::Progress(std::string label, double total, std::string unit, ProgressStyle style,
                   std::ostream& out, double line_interval_s, Clock clock)
    : label_(std::move(label)),
      total_(total),
      unit_(std::move(unit)),
      style_(style),
      out_(out),
      line_interval_s_(line_interval_s),
      clock_(clock ? std::move(clock) : Clock(steady_seconds)) {
  start_s_ = clock_();
}

std::string Progress::status_line(double done, double elapsed_s) const {
  const double fraction = total_ > 0.0 ? std::clamp(done / total_, 0.0, 1.0) : 1.0;
  const double eta_s =
      fraction >= eta_min_fraction ? elapsed_s * (1.0 - fraction) / fraction : -1.0;
  return label_ + ": " + std::to_string(static_cast<int>(std::floor(100.0 * fraction))) + "% (" +
         amount(done) + "/" + amount(total_) + " " + unit_ + "), " +
         format_duration(elapsed_s) + " elapsed, ETA " + format_duration(eta_s);
}

void Progress::draw(double done, double elapsed_s) {
  if (style_ == ProgressStyle::bar) {
    const double fraction = total_ > 0.0 ? std::clamp(done / total_, 0.0, 1.0) : 1.0;
    const int filled = static_cast<int>(std::lround(fraction * bar_width));
    out_ << "\r[" << std::string(static_cast<std::size_t>(filled), '#')
         << std::string(static_cast<std::size_t>(bar_width - filled), '.') << "] "
         << status_line(done, elapsed_s) << "\x1b[K" << std::flush;
  } else {
    out_ << status_line(done, elapsed_s) << '\n' << std::flush;
  }
}

void Progress::update(double done) {
  if (style_ == ProgressStyle::quiet || finished_) return;
  const double now = clock_();
  const double interval = style_ == ProgressStyle::bar ? bar_redraw_s : line_interval_s_;
  if (now - last_draw_s_ < interval) return;
  last_draw_s_ = now;
  draw(done, now - start_s_);
}

void Progress::finish() {
  if (style_ == ProgressStyle::quiet || finished_) return;
  finished_ = true;
  draw(total_, clock_() - start_s_);
  if (style_ == ProgressStyle::bar) out_ << '\n' << std::flush;
}

}  // namespace suffusion
