// The error of an input the user can fix, shared by the libraries that read inputs and the CLI
// that maps it to its exit code (2) and message.
#pragma once

#include <stdexcept>

namespace suffusion {

// An input the user can fix (a missing file, a file of the wrong kind, a bad option value).
class BadInput : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace suffusion
