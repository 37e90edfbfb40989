// Opening a run file named on the command line; a file that is missing or not a run file is
// the user's input error (exit code 2), not a failed run.
#pragma once

#include <string>

#include "commands.hpp"
#include "suffusion/common/run_file.hpp"

namespace suffusion::cli {

inline RunReader open_run(const std::string& file) {
  try {
    return RunReader(file);
  } catch (const std::runtime_error& error) {
    throw BadInput(error.what());
  }
}

}  // namespace suffusion::cli
