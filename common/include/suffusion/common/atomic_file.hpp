// Replacing a file so that a process killed at any moment leaves either the old file or the
// new one, complete: write a temporary beside it, flush it to disk, rename it over the target
// (atomic on POSIX file systems), flush the directory.
#pragma once

#include <filesystem>
#include <functional>

namespace suffusion {

// Calls write(temporary) to produce the new content, then commits it to `target`.
// Throws std::runtime_error naming the file when a step fails.
void replace_atomically(const std::filesystem::path& target,
                        const std::function<void(const std::filesystem::path&)>& write);

}  // namespace suffusion
