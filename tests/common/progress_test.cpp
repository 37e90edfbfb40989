// Progress reporting with a fake clock: ETA, periodic plain lines, bar redraws, quiet mode,
// and the duration format.
#include <gtest/gtest.h>

#include <sstream>

#include "suffusion/common/format.hpp"
#include "suffusion/common/progress.hpp"

namespace suffusion {
namespace {

TEST(Progress, StatusLineEstimatesRemainingTimeFromRate) {
  std::ostringstream out;
  double now = 0.0;
  Progress p("export", 1000, "rows", ProgressStyle::lines, out, 10.0, [&] { return now; });
  // 250 of 1000 rows in 30 s: 90 s remain at that rate.
  EXPECT_EQ(p.status_line(250, 30.0), "export: 25% (250/1000 rows), 30 s elapsed, ETA 1 min 30 s");
  EXPECT_EQ(p.status_line(0, 5.0), "export: 0% (0/1000 rows), 5 s elapsed, ETA ?");
  // Below 1 % done the rate is too uncertain to extrapolate.
  EXPECT_EQ(p.status_line(9, 5.0), "export: 0% (9/1000 rows), 5 s elapsed, ETA ?");
  Progress big("export", 3e6, "rows", ProgressStyle::lines, out, 10.0, [&] { return now; });
  EXPECT_EQ(big.status_line(1.5e6, 2.0), "export: 50% (1500000/3000000 rows), 2 s elapsed, ETA 2 s");
}

TEST(Progress, PlainLinesAtTheInterval) {
  std::ostringstream out;
  double now = 0.0;
  Progress p("run", 100, "s", ProgressStyle::lines, out, 10.0, [&] { return now; });
  for (int k = 0; k <= 100; ++k) {  // one update per simulated second of wall time
    now = k;
    p.update(k);
  }
  p.finish();
  std::istringstream lines(out.str());
  std::string line;
  int count = 0;
  while (std::getline(lines, line)) ++count;
  EXPECT_EQ(count, 12);  // t = 0, 10, ..., 100 and the final line
  EXPECT_NE(out.str().find("run: 100% (100/100 s), 1 min 40 s elapsed, ETA 0 s\n"),
            std::string::npos) << out.str();
  EXPECT_EQ(out.str().find('\r'), std::string::npos);
}

TEST(Progress, BarRedrawsInPlace) {
  std::ostringstream out;
  double now = 0.0;
  Progress p("run", 10, "steps", ProgressStyle::bar, out, 10.0, [&] { return now; });
  now = 1.0;
  p.update(5);
  EXPECT_EQ(out.str().substr(0, 33), "\r[###############...............]");
  p.finish();
  EXPECT_EQ(out.str().back(), '\n');
}

TEST(Progress, QuietWritesNothing) {
  std::ostringstream out;
  Progress p("run", 10, "steps", ProgressStyle::quiet, out);
  p.update(5);
  p.finish();
  EXPECT_TRUE(out.str().empty());
}

TEST(Format, Durations) {
  EXPECT_EQ(format_duration(0.4), "0 s");
  EXPECT_EQ(format_duration(59.6), "1 min 00 s");
  EXPECT_EQ(format_duration(3725.0), "1 h 02 min");
  EXPECT_EQ(format_duration(-1.0), "?");
}

TEST(Format, NumbersReadBackExactly) {
  for (double x : {0.35, 7.5e-5, 1.0 / 3.0, 50.0}) {
    EXPECT_EQ(std::stod(format_number(x)), x);
  }
  EXPECT_EQ(format_number(50.0), "50");
}

}  // namespace
}  // namespace suffusion
