// Progress of long work on stderr: a bar with ETA when stderr is a terminal, plain lines at a
// fixed interval otherwise (logs, CI), nothing when quiet.
#pragma once

#include <functional>
#include <iosfwd>
#include <string>

namespace suffusion {

enum class ProgressStyle { bar, lines, quiet };

// bar if stderr is a terminal, else lines; quiet wins.
ProgressStyle progress_style_for_stderr(bool quiet);

class Progress {
 public:
  using Clock = std::function<double()>;  // seconds, monotonic

  // `total` is in the caller's unit of work (rows, simulated seconds, cases) and `unit` names it.
  Progress(std::string label, double total, std::string unit, ProgressStyle style,
           std::ostream& out, double line_interval_s = 10.0, Clock clock = {});

  void update(double done);  // cheap when nothing is due; call as often as convenient
  void finish();             // the final 100 % line

  // "label: 45% (450/1000 rows), 12 s elapsed, ETA 15 s"
  std::string status_line(double done, double elapsed_s) const;

 private:
  void draw(double done, double elapsed_s);

  std::string label_;
  double total_;
  std::string unit_;
  ProgressStyle style_;
  std::ostream& out_;
  double line_interval_s_;
  Clock clock_;
  double start_s_ = 0.0;
  double last_draw_s_ = -1.0e300;
  bool finished_ = false;
};

}  // namespace suffusion
