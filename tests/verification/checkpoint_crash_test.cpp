// The crash test: a child process committing checkpoints is killed with SIGKILL at random
// moments; every time, the checkpoint on disk must read back complete and bit-identical to
// the last one the child reported committed (or the one after it, when the kill fell
// between the rename and the report).
#include <gtest/gtest.h>

#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstring>
#include <random>
#include <string>
#include <thread>

#include "deterministic_checkpoint.hpp"
#include "suffusion/common/checkpoint.hpp"
#include "suffusion/common/run_file.hpp"
#include "temp_dir.hpp"

extern char** environ;

namespace suffusion {
namespace {

constexpr int trials = 24;

// Starts the writer with its stdout on a pipe; returns its pid and the pipe's read end.
std::pair<pid_t, int> start_writer(const std::string& mode, const std::string& file) {
  int pipe_fds[2];
  if (::pipe(pipe_fds) != 0) throw std::runtime_error("pipe failed");
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_adddup2(&actions, pipe_fds[1], STDOUT_FILENO);
  posix_spawn_file_actions_addclose(&actions, pipe_fds[0]);
  std::string program = SUFFUSION_CRASH_WRITER;
  std::string mode_argument = mode;
  std::string file_argument = file;
  char* argv[] = {program.data(), mode_argument.data(), file_argument.data(), nullptr};
  pid_t pid = 0;
  const int status = posix_spawn(&pid, program.c_str(), &actions, nullptr, argv, environ);
  posix_spawn_file_actions_destroy(&actions);
  ::close(pipe_fds[1]);
  if (status != 0) throw std::runtime_error("cannot start " + program + ": " + std::strerror(status));
  return {pid, pipe_fds[0]};
}

// The last "committed K" in everything the writer printed; -1 if none.
long long last_committed(int fd) {
  std::string text;
  char buffer[4096];
  ssize_t n = 0;
  while ((n = ::read(fd, buffer, sizeof buffer)) > 0) text.append(buffer, static_cast<std::size_t>(n));
  long long last = -1;
  std::size_t at = 0;
  while ((at = text.find("committed ", at)) != std::string::npos) {
    at += 10;
    const std::size_t end = text.find('\n', at);
    if (end == std::string::npos) break;  // a report cut short by the kill
    last = std::stoll(text.substr(at, end - at));
  }
  return last;
}

// Runs the writer in `mode` on `file`, kills it after `delay_ms`, returns its last report.
long long run_and_kill(const std::string& mode, const std::string& file, int delay_ms) {
  const auto [pid, out] = start_writer(mode, file);
  std::this_thread::sleep_for(std::chrono::milliseconds(delay_ms));
  EXPECT_EQ(::kill(pid, SIGKILL), 0);
  int status = 0;
  ::waitpid(pid, &status, 0);
  EXPECT_TRUE(WIFSIGNALED(status)) << "writer exited by itself, status " << status;
  const long long reported = last_committed(out);
  ::close(out);
  return reported;
}

TEST(CheckpointCrash, SigkillAtRandomMomentsLeavesTheLastCommitReadable) {
  testing::TempDir dir;
  std::mt19937 random(20261213);
  std::uniform_int_distribution<int> delay_ms(5, 250);
  int trials_with_commits = 0;
  for (int trial = 0; trial < trials; ++trial) {
    const std::string file = (dir / ("trial" + std::to_string(trial) + ".h5")).string();
    const long long reported = run_and_kill("checkpoint", file, delay_ms(random));

    const std::optional<Checkpoint> read = read_checkpoint(file);  // throws if damaged
    if (reported < 0 && !read) continue;  // killed before the first commit: nothing to check
    ASSERT_TRUE(read.has_value()) << "trial " << trial << ": no checkpoint after commit "
                                  << reported;
    ++trials_with_commits;
    EXPECT_TRUE(read->step == reported || read->step == reported + 1)
        << "trial " << trial << ": read step " << read->step << ", last reported " << reported;
    EXPECT_TRUE(*read == testing::deterministic_checkpoint(read->step))
        << "trial " << trial << ": checkpoint " << read->step << " differs from what was written";
  }
  // The kills must have landed after commits in most trials, or the test proved nothing.
  EXPECT_GE(trials_with_commits, trials - 4);
}

// The same for a run file that appends rows and commits every 100 rows: the checkpoint is
// intact, and the rows it covers are on disk in the run file, bit-identical.
TEST(CheckpointCrash, SigkillDuringAppendsKeepsTheCommittedRows) {
  testing::TempDir dir;
  std::mt19937 random(1213);
  std::uniform_int_distribution<int> delay_ms(20, 300);
  int trials_with_commits = 0;
  for (int trial = 0; trial < trials; ++trial) {
    const auto file = dir / ("run" + std::to_string(trial) + ".h5");
    const long long reported = run_and_kill("run", file.string(), delay_ms(random));
    const std::optional<Checkpoint> checkpoint = read_checkpoint(checkpoint_path_for(file));
    if (reported < 0 && !checkpoint) continue;
    ASSERT_TRUE(checkpoint.has_value()) << "trial " << trial;
    ++trials_with_commits;
    EXPECT_TRUE(checkpoint->step == reported || checkpoint->step == reported + 100)
        << "trial " << trial << ": checkpoint step " << checkpoint->step << ", reported "
        << reported;
    EXPECT_EQ(checkpoint->series_rows, static_cast<std::uint64_t>(checkpoint->step + 1));
    const RunReader run(file);
    const SeriesData square = run.series("square");
    ASSERT_GE(square.values.size(), checkpoint->series_rows) << "trial " << trial;
    for (std::uint64_t r = 0; r < checkpoint->series_rows; ++r) {
      ASSERT_EQ(square.values[r], static_cast<double>(r) * static_cast<double>(r))
          << "trial " << trial << " row " << r;
    }
  }
  EXPECT_GE(trials_with_commits, trials - 4);
}

TEST(CheckpointCrash, DamagedCheckpointIsReportedNotReturned) {
  testing::TempDir dir;
  const auto file = dir / "c.h5";
  write_checkpoint(file, testing::deterministic_checkpoint(3));
  std::filesystem::resize_file(file, std::filesystem::file_size(file) / 2);
  try {
    read_checkpoint(file);
    FAIL() << "a truncated checkpoint was accepted";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("is damaged or incomplete"), std::string::npos)
        << e.what();
  }
}

TEST(CheckpointCrash, ChecksumDetectsChangedValues) {
  Checkpoint a = testing::deterministic_checkpoint(1);
  Checkpoint b = a;
  b.reals["positions"][7] = std::nextafter(b.reals["positions"][7], 3.0);
  EXPECT_NE(checksum(a), checksum(b));
}

}  // namespace
}  // namespace suffusion
