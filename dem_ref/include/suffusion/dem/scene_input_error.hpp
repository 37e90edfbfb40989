// An input the user can fix that the DEM run of a scene refuses: a scene value (e.g. a time
// step above the stability limit) or a run file whose checkpoint cannot be resumed. The
// command line reports it as bad input.
#pragma once

#include <stdexcept>

namespace suffusion::dem {

struct SceneInputError : std::invalid_argument {
  using std::invalid_argument::invalid_argument;
};

}  // namespace suffusion::dem
