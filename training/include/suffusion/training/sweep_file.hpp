// A sweep of reference runs (`suffusion train sweep`, kind = "sweep"): the scenes matched by a
// file pattern, each run with seeds 1..N at one fidelity, their run files in one folder.
#pragma once

#include <cstdint>
#include <string>

#include "suffusion/common/config.hpp"

namespace suffusion {

struct SweepFile {
  std::string name;
  std::string scenes;        // a path whose file name may hold one '*' (relative: to the working directory)
  std::int64_t seeds = 1;
  std::int64_t fidelity = 1;
  std::string out_dir;
  std::int64_t processes = 2;
};

namespace config {
const SceneSchema& sweep_schema();
}

SweepFile make_sweep(const config::SceneTable& table);

}  // namespace suffusion
