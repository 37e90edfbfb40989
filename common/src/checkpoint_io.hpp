// Writing and reading a Checkpoint as an HDF5 group, private to common/.
#pragma once

#include <hdf5.h>

#include <optional>

#include "suffusion/common/checkpoint.hpp"

namespace suffusion::h5 {

void write_checkpoint_group(hid_t parent, const char* name, const Checkpoint& checkpoint);

// nullopt when `parent` has no such group; std::runtime_error when it is damaged.
std::optional<Checkpoint> read_checkpoint_group(hid_t parent, const char* name);

}  // namespace suffusion::h5
