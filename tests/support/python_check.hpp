// Python reads files back as an independent check of the writers (h5py for HDF5, the standard
// library's XML parser for XDMF and VTK). scripts/install-deps.sh installs python3-h5py, which
// brings python3: a missing module fails the test that needs it, naming the package.
#pragma once

#include <gtest/gtest.h>

#include <cstdlib>
#include <string>

namespace suffusion::testing {

inline constexpr const char* python = "/usr/bin/python3";

inline ::testing::AssertionResult python_imports(const std::string& module, const std::string& package) {
  const std::string command = std::string(python) + " -c 'import " + module + "' 2>/dev/null";
  if (std::system(command.c_str()) == 0) return ::testing::AssertionSuccess();
  return ::testing::AssertionFailure() << python << " cannot import " << module << ": the package " << package
                                       << " is missing (scripts/install-deps.sh installs it)";
}

}  // namespace suffusion::testing
