// Zero heap allocations on the reading path: this binary interposes malloc, calloc and realloc
// (allocation_counter.hpp; operator new calls malloc) and counts the calls made while parsing
// lines of every kind after the header, screening the readings, and reading lines from a file.
#include <gtest/gtest.h>

#include <fstream>
#include <string>
#include <vector>

#include "allocation_counter.hpp"
#include "readings_test_layout.hpp"
#include "suffusion/monitor/line_source.hpp"
#include "suffusion/monitor/reading_parser.hpp"
#include "suffusion/monitor/reading_screen.hpp"
#include "temp_dir.hpp"

namespace {

using namespace suffusion::monitor;
using readings_test::piezometer_layout;

// Parses and screens every line `rounds` times, each round later in time; returns the allocations
// counted and the readings taken.
long allocations_of(ReadingParser& parser, const std::vector<std::string>& lines, int rounds, int& taken) {
  ReadingScreen screen(parser.layout().sensors.size(), {.gap_s = 3600.0, .stuck_count = 3});
  Reading r;
  taken = 0;
  test_support::start_counting();
  for (int round = 0; round < rounds; ++round) {
    for (const std::string& line : lines) {
      const LineOutcome outcome = parser.parse(line, r);
      if (outcome.kind != LineKind::reading) continue;
      r.time_s += 1e6 * round;
      taken += screen.screen(r).take;
    }
  }
  return test_support::stop_counting();
}

TEST(ReadingAllocations, TheCounterSeesTheParsersSetupAndItsHeader) {
  test_support::start_counting();
  ReadingParser parser(piezometer_layout(InputFormat::csv));  // copies the names
  Reading r;
  parser.parse("time_d,head_m,pore_kPa,settlement_mm", r);  // the column map
  EXPECT_GE(test_support::stop_counting(), 5);
}

TEST(ReadingAllocations, NoneInCsvParsingAfterTheHeaderNorInTheScreen) {
  ReadingParser parser(piezometer_layout(InputFormat::csv));
  Reading r;
  ASSERT_EQ(parser.parse("time_d,note,head_m,pore_kPa,settlement_mm", r).kind, LineKind::header);
  const std::vector<std::string> lines = {
      "1,a,3.25,150,2.5",           "2,\"b, c\",3.25,150,2.5\r",  "3,,nan,abc,",
      "4,d,3.25,150000,2500",       "4,d,3.25,150,2.5",           "1,e,3.25,150,2.5",  // duplicate, out of order
      "5,f,3.25",                   ",g,3.25,150,2.5",            "x,h,3.25,150,2.5",
      "# comment",                  "",                           std::string(max_line_bytes + 1, '9'),
      "6,\"open,3.25,150,2.5",      "7,i,3.25,150,2.5",           "8,j,3.25,150,2.5",
  };
  int taken = 0;
  EXPECT_EQ(allocations_of(parser, lines, 100, taken), 0);
  EXPECT_EQ(taken, 100 * 6);  // at 1, 2, 3, 4, 7, 8 d
}

TEST(ReadingAllocations, NoneInJsonLineParsing) {
  ReadingLayout layout = piezometer_layout(InputFormat::json_lines);
  layout.sensors[readings_test::head].field = "\xce\x94h";
  ReadingParser parser(layout);
  const std::vector<std::string> lines = {
      R"({"time_d": 1, "\u0394h": 3.25, "pore_kPa": 150, "settlement_mm": 2.5, "site": "A"})",
      R"({"time_d": 2, "\u0394h": null, "pore_kPa": "150", "settlement_mm": NaN})",
      R"({"time_d": 3, "\u0394h": [1], "pore_kPa": 150})",
      R"({"time_d": 3, "pore_kPa": 150 "settlement_mm": 1})",
      R"({"time_d": 3, "pore_kPa": 150, "pore_kPa": 150})",
      R"({"time_d": "3"})",
      R"({"head": 3})",
      R"({"time_d": 4, "pore_kPa": 150000, "settlement_mm": 1e999})",
  };
  int taken = 0;
  EXPECT_EQ(allocations_of(parser, lines, 100, taken), 0);
  EXPECT_EQ(taken, 100 * 3);
}

TEST(ReadingAllocations, NoneInLineSourceReadsOnceItsBufferHoldsTheLongestLine) {
  suffusion::testing::TempDir dir;
  {
    std::ofstream out(dir / "r.csv");
    for (int k = 0; k < 5000; ++k) out << k << ",3.25,150,2.5\n";
  }
  LineSource source({(dir / "r.csv").string()});
  std::size_t lines = 0, bytes = 0;
  test_support::start_counting();
  while (const auto line = source.next()) {
    ++lines;
    bytes += line->size();
  }
  EXPECT_EQ(test_support::stop_counting(), 0);
  EXPECT_EQ(lines, 5000u);
  EXPECT_EQ(bytes, 5000u * 13u + 10u * 1u + 90u * 2u + 900u * 3u + 4000u * 4u);  // 13 + digits of k
}

}  // namespace
