// The crash test: a child process appending rows to a run file and committing checkpoints is
// killed with SIGKILL at random moments. Every time, the run file must open, and its
// checkpoint must read back complete and bit-identical to the last one the child reported
// committed (or the one after it, when the kill fell between the rename and the report),
// with exactly the series rows that checkpoint covers.
#include <gtest/gtest.h>

#include <hdf5.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <cstring>
#include <random>
#include <string>
#include <thread>

#include "deterministic_checkpoint.hpp"
#include "suffusion/common/run_file.hpp"
#include "temp_dir.hpp"

extern char** environ;

namespace suffusion {
namespace {

constexpr int trials = 24;

// Starts the writer with its stdout on a pipe; returns its pid and the pipe's read end.
std::pair<pid_t, int> start_writer(const std::string& file) {
  int pipe_fds[2];
  if (::pipe(pipe_fds) != 0) throw std::runtime_error("pipe failed");
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_adddup2(&actions, pipe_fds[1], STDOUT_FILENO);
  posix_spawn_file_actions_addclose(&actions, pipe_fds[0]);
  std::string program = SUFFUSION_CRASH_WRITER;
  std::string argument = file;
  char* argv[] = {program.data(), argument.data(), nullptr};
  pid_t pid = 0;
  const int status = posix_spawn(&pid, program.c_str(), &actions, nullptr, argv, environ);
  posix_spawn_file_actions_destroy(&actions);
  ::close(pipe_fds[1]);
  if (status != 0) throw std::runtime_error("cannot start " + program + ": " + std::strerror(status));
  return {pid, pipe_fds[0]};
}

// Reads the writer's reports into `text` until EOF, or only up to the first full line.
void read_reports(int fd, std::string& text, bool first_line_only) {
  char c = 0;
  while (::read(fd, &c, 1) == 1) {
    text += c;
    if (first_line_only && c == '\n') return;
  }
}

// The last "committed K" in the writer's reports; -1 if none.
long long last_committed(const std::string& text) {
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

// Runs the writer on `file` and kills it `delay_ms` after its first commit (or after its start,
// when `after_first_commit` is false); returns its last report.
long long run_and_kill(const std::string& file, int delay_ms, bool after_first_commit) {
  const auto [pid, out] = start_writer(file);
  std::string reports;
  if (after_first_commit) read_reports(out, reports, true);
  std::this_thread::sleep_for(std::chrono::milliseconds(delay_ms));
  EXPECT_EQ(::kill(pid, SIGKILL), 0);
  int status = 0;
  ::waitpid(pid, &status, 0);
  EXPECT_TRUE(WIFSIGNALED(status)) << "writer exited by itself, status " << status;
  read_reports(out, reports, false);
  ::close(out);
  return last_committed(reports);
}

TEST(CheckpointCrash, SigkillAtRandomMomentsLeavesTheLastCommitReadable) {
  testing::TempDir dir;
  std::mt19937 random(20261213);
  std::uniform_int_distribution<int> delay_ms(0, 300);
  int trials_with_commits = 0;
  for (int trial = 0; trial < trials; ++trial) {
    const auto file = dir / ("run" + std::to_string(trial) + ".h5");
    // One trial in four kills from the start, so that creation and the first commit are hit too.
    const bool after_first_commit = trial % 4 != 0;
    const long long reported = run_and_kill(file.string(), delay_ms(random), after_first_commit);
    if (after_first_commit) {
      EXPECT_GE(reported, 0) << "trial " << trial;
    }
    if (reported < 0 && !std::filesystem::exists(file)) continue;  // killed before creation

    const RunReader run(file);  // throws if the file is damaged
    EXPECT_FALSE(run.complete());
    const std::optional<Checkpoint> read = run.checkpoint();  // throws if damaged
    if (reported < 0 && !read) continue;  // killed before the first commit
    ASSERT_TRUE(read.has_value()) << "trial " << trial << ": no checkpoint after commit "
                                  << reported;
    ++trials_with_commits;
    EXPECT_TRUE(read->step == reported || read->step == reported + 1)
        << "trial " << trial << ": read step " << read->step << ", last reported " << reported;
    EXPECT_TRUE(*read == testing::deterministic_checkpoint(read->step))
        << "trial " << trial << ": checkpoint " << read->step << " differs from what was written";
    const SeriesData square = run.series("square");
    ASSERT_EQ(square.values.size(), read->series_rows) << "trial " << trial;
    for (std::uint64_t r = 0; r < read->series_rows; ++r) {
      ASSERT_EQ(square.values[r], static_cast<double>(r) * static_cast<double>(r))
          << "trial " << trial << " row " << r;
    }
  }
  EXPECT_GE(trials_with_commits, trials * 3 / 4);
}

TEST(CheckpointCrash, ChangedCheckpointValueIsReportedNotReturned) {
  testing::TempDir dir;
  const auto file = dir / "run.h5";
  {
    RunWriter writer(file, {"test", "1", "c", "", 0, 1}, {});
    writer.commit(testing::deterministic_checkpoint(3));
    writer.close();
  }
  {  // change one stored value behind the library's back
    const hid_t h5 = H5Fopen(file.c_str(), H5F_ACC_RDWR, H5P_DEFAULT);
    ASSERT_GE(h5, 0);
    const hid_t dataset = H5Dopen2(h5, "/checkpoint/reals/positions", H5P_DEFAULT);
    ASSERT_GE(dataset, 0);
    std::vector<double> values = testing::deterministic_checkpoint(3).reals["positions"];
    values[7] = std::nextafter(values[7], 3.0);
    ASSERT_GE(H5Dwrite(dataset, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, values.data()), 0);
    H5Dclose(dataset);
    H5Fclose(h5);
  }
  try {
    RunReader(file).checkpoint();
    FAIL() << "a changed checkpoint was accepted";
  } catch (const RunFileError& e) {  // the file's seal, before HDF5 reads the changed checkpoint
    EXPECT_NE(std::string(e.what()).find("is damaged: its CRC-32 is"), std::string::npos) << e.what();
  }
}

TEST(CheckpointCrash, TruncatedRunFileIsReported) {
  testing::TempDir dir;
  const auto file = dir / "run.h5";
  {
    RunWriter writer(file, {"test", "1", "c", "", 0, 1}, {});
    writer.commit(testing::deterministic_checkpoint(3));
  }
  std::filesystem::resize_file(file, std::filesystem::file_size(file) / 2);
  EXPECT_THROW(
      {
        const RunReader run(file);
        run.checkpoint();
      },
      std::runtime_error);
}

}  // namespace
}  // namespace suffusion
