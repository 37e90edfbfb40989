// The line source: a file to its end, a followed file that another thread appends to, truncates
// or replaces, standard input from a pipe, and the messages for files that cannot be read.
#include <gtest/gtest.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

#include "suffusion/monitor/line_source.hpp"
#include "suffusion/monitor/reading_parser.hpp"
#include "temp_dir.hpp"

namespace {

using namespace suffusion::monitor;
using suffusion::testing::TempDir;
using namespace std::chrono_literals;

void write_file(const std::filesystem::path& path, const std::string& text) {
  std::ofstream(path, std::ios::binary) << text;
}

void append(const std::filesystem::path& path, const std::string& text) {
  std::ofstream(path, std::ios::binary | std::ios::app) << text;
}

// Every line until the end.
std::vector<std::string> all_lines(LineSource& source) {
  std::vector<std::string> lines;
  while (const auto line = source.next()) lines.emplace_back(*line);
  return lines;
}

// A following source that stops 0.5 s after its last line (ten times the writers' pauses),
// looking every 10 ms.
LineSourceSettings following(const std::filesystem::path& path) {
  return {path.string(), true, 0.01, 0.5};
}

TEST(LineSource, AFileIsReadLineByLineWithoutItsNewlines) {
  TempDir dir;
  write_file(dir / "r.csv", "time_d,head_m\r\n1,3.2\r\n\n# note\n2,3.3\n");
  LineSource source({(dir / "r.csv").string()});
  EXPECT_EQ(all_lines(source), (std::vector<std::string>{"time_d,head_m\r", "1,3.2\r", "", "# note", "2,3.3"}));
  EXPECT_EQ(source.line_number(), 5u);
  EXPECT_FALSE(source.next());  // and stays at the end
}

TEST(LineSource, ALastLineWithoutANewlineCountsWhenNotFollowing) {
  TempDir dir;
  write_file(dir / "r.csv", "time_d,head_m\n1,3.2");
  LineSource source({(dir / "r.csv").string()});
  EXPECT_EQ(all_lines(source), (std::vector<std::string>{"time_d,head_m", "1,3.2"}));
  write_file(dir / "empty.csv", "");
  LineSource empty({(dir / "empty.csv").string()});
  EXPECT_FALSE(empty.next());
  EXPECT_EQ(empty.line_number(), 0u);
}

TEST(LineSource, LinesLongerThanAnyBufferComeWholeAndOver64KiBCut) {
  TempDir dir;
  // 70000 bytes fit in the buffer at once, 200000 do not: both come cut.
  const std::string long_line(40000, '7'), too_long(70000, '8'), far_too_long(200000, '9');
  write_file(dir / "r.csv", "a\n" + long_line + "\n" + too_long + "\n" + far_too_long + "\nb\n");
  LineSource source({(dir / "r.csv").string()});
  const std::vector<std::string> lines = all_lines(source);
  ASSERT_EQ(lines.size(), 5u);
  EXPECT_EQ(lines[1], long_line);
  EXPECT_EQ(lines[2], std::string(max_line_bytes + 1, '8'));  // which the parser refuses as too long
  EXPECT_EQ(lines[3], std::string(max_line_bytes + 1, '9'));
  EXPECT_EQ(lines[4], "b");
  EXPECT_EQ(source.line_number(), 5u);
}

TEST(LineSource, AFollowedFileGivesTheLinesAnotherThreadAppendsAndStopsWhenIdle) {
  TempDir dir;
  const auto path = dir / "r.csv";
  write_file(path, "time_d,head_m\n");
  std::thread logger([&] {
    for (int k = 1; k <= 5; ++k) {
      std::this_thread::sleep_for(30ms);
      append(path, std::to_string(k) + ",3.");  // a line written in two parts
      std::this_thread::sleep_for(20ms);
      append(path, std::to_string(k) + "\n");
    }
    append(path, "6,unfinished");  // no newline: waits for it, and is not given at the stop
  });
  LineSource source(following(path));
  const auto start = std::chrono::steady_clock::now();
  const std::vector<std::string> lines = all_lines(source);
  const double took_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  logger.join();
  EXPECT_EQ(lines, (std::vector<std::string>{"time_d,head_m", "1,3.1", "2,3.2", "3,3.3", "4,3.4", "5,3.5"}));
  EXPECT_EQ(source.truncations(), 0u);
  EXPECT_GE(took_s, 0.25 + 0.5);  // five lines 50 ms apart, then the idle stop
  EXPECT_LT(took_s, 5.0);
}

TEST(LineSource, AFollowedFileTruncatedIsReadAgainFromItsStart) {
  TempDir dir;
  const auto path = dir / "r.csv";
  write_file(path, "time_d,head_m\n1,3.1\n2,3.2\n3,3.");
  LineSource source(following(path));
  EXPECT_EQ(*source.next(), "time_d,head_m");
  EXPECT_EQ(*source.next(), "1,3.1");
  EXPECT_EQ(*source.next(), "2,3.2");
  std::thread logger([&] {
    std::this_thread::sleep_for(50ms);
    write_file(path, "time_d,head_m\n4,3.4\n");  // truncated and written again (copytruncate)
  });
  EXPECT_EQ(*source.next(), "time_d,head_m");  // "3,3." was dropped with the old contents
  EXPECT_EQ(*source.next(), "4,3.4");
  logger.join();
  EXPECT_FALSE(source.next());
  EXPECT_EQ(source.truncations(), 1u);
  EXPECT_EQ(source.line_number(), 5u);
}

TEST(LineSource, AFollowedFileRotatedIsReopenedUnderItsName) {
  TempDir dir;
  const auto path = dir / "r.csv";
  write_file(path, "time_d,head_m\n1,3.1\n");
  LineSource source(following(path));
  EXPECT_EQ(*source.next(), "time_d,head_m");
  EXPECT_EQ(*source.next(), "1,3.1");
  std::thread logger([&] {
    std::this_thread::sleep_for(50ms);
    std::filesystem::rename(path, dir / "r.csv.1");
    write_file(path, "time_d,head_m\n2,3.2\n3,3.3\n");  // longer than the old: no truncation seen
  });
  EXPECT_EQ(all_lines(source), (std::vector<std::string>{"time_d,head_m", "2,3.2", "3,3.3"}));
  logger.join();
  EXPECT_EQ(source.truncations(), 1u);
}

TEST(LineSource, AStopRequestEndsTheWaitOfAFollowedFile) {
  TempDir dir;
  write_file(dir / "r.csv", "1\n");
  LineSource source({(dir / "r.csv").string(), true, 0.01});  // never idle
  EXPECT_EQ(*source.next(), "1");
  std::thread handler([] {
    std::this_thread::sleep_for(50ms);
    LineSource::request_stop();
  });
  EXPECT_FALSE(source.next());
  handler.join();
  EXPECT_TRUE(LineSource::stop_requested());
  LineSource::clear_stop_request();
  EXPECT_FALSE(LineSource::stop_requested());
}

TEST(LineSource, StandardInputFromAPipeEndsWhenItsWriterCloses) {
  int pipe_ends[2];
  ASSERT_EQ(::pipe(pipe_ends), 0);
  const int saved_stdin = ::dup(STDIN_FILENO);
  ASSERT_EQ(::dup2(pipe_ends[0], STDIN_FILENO), STDIN_FILENO);
  ::close(pipe_ends[0]);
  std::thread writer([&] {
    const std::string text = "time_d,head_m\n1,3.1\n2,3.2";  // the last line without a newline
    for (const char c : text) {
      ASSERT_EQ(::write(pipe_ends[1], &c, 1), 1);
      if (c == '\n') std::this_thread::sleep_for(20ms);
    }
    ::close(pipe_ends[1]);
  });
  std::vector<std::string> lines;
  {
    LineSource source({"-", false, 0.01});
    lines = all_lines(source);
  }
  writer.join();
  ::dup2(saved_stdin, STDIN_FILENO);
  ::close(saved_stdin);
  EXPECT_EQ(lines, (std::vector<std::string>{"time_d,head_m", "1,3.1", "2,3.2"}));
}

TEST(LineSource, AFileThatCannotBeOpenedIsRefusedNamingIt) {
  TempDir dir;
  const std::string missing = (dir / "no-such.csv").string();
  try {
    LineSource source({missing});
    FAIL() << "a missing file was opened";
  } catch (const std::runtime_error& e) {
    EXPECT_EQ(std::string(e.what()), "readings file '" + missing +
                                         "': cannot be opened (No such file or directory); accepted: a readable "
                                         "file, or - for standard input");
  }
  try {
    LineSource source({dir.path().string()});
    FAIL() << "a directory was opened";
  } catch (const std::runtime_error& e) {
    EXPECT_EQ(std::string(e.what()), "readings file '" + dir.path().string() +
                                         "': is a directory; accepted: a readable file, or - for standard input");
  }
  EXPECT_THROW(LineSource({missing, true, 0.0}), std::invalid_argument);  // the settings first
}

}  // namespace
