// The suffusion executable as a child process, for the end-to-end tests: started with its output
// in a file (or discarded), in the test's working directory or another, and waited for; or
// killed with SIGKILL once its run file holds a checkpoint the test accepts, so that where a
// run is interrupted depends on what it has written, not on the clock.
#pragma once

#include <fcntl.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <exception>
#include <filesystem>
#include <functional>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include "suffusion/common/run_file.hpp"

namespace suffusion::testing {

struct Launch {
  std::filesystem::path log;          // receives stdout and stderr; empty: discarded
  std::filesystem::path working_dir;  // empty: the test's own
};

inline pid_t start_process(const std::string& program, const std::vector<std::string>& arguments,
                           const Launch& launch = {}) {
  const pid_t pid = ::fork();
  if (pid == 0) {
    std::vector<char*> argv{const_cast<char*>(program.c_str())};
    for (const std::string& a : arguments) argv.push_back(const_cast<char*>(a.c_str()));
    argv.push_back(nullptr);
    const int out = ::open(launch.log.empty() ? "/dev/null" : launch.log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    ::dup2(out, 1);
    ::dup2(out, 2);
    if (!launch.working_dir.empty() && ::chdir(launch.working_dir.c_str()) != 0) ::_exit(127);
    ::execv(program.c_str(), argv.data());
    ::_exit(127);
  }
  return pid;
}

// The exit status; -1 when the process did not exit by itself.
inline int wait_for(pid_t pid) {
  int status = 0;
  ::waitpid(pid, &status, 0);
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

// Kills the process once `file` holds a checkpoint that `ready` accepts, looking every 20 ms;
// false when the process ended first.
inline bool kill_when(pid_t pid, const std::filesystem::path& file, const std::function<bool(const Checkpoint&)>& ready) {
  while (true) {
    int status = 0;
    if (::waitpid(pid, &status, WNOHANG) == pid) return false;
    try {
      if (std::filesystem::exists(file)) {
        const std::optional<Checkpoint> c = RunReader(file).checkpoint();
        if (c && ready(*c)) {
          ::kill(pid, SIGKILL);
          ::waitpid(pid, &status, 0);
          return true;
        }
      }
    } catch (const std::exception&) {
      // renamed under us: look again
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
}

}  // namespace suffusion::testing
