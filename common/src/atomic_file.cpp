#include "suffusion/common/atomic_file.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <stdexcept>
#include <string>

namespace suffusion {

namespace {
void sync_to_disk(const std::filesystem::path& path, int flags) {
  const int fd = ::open(path.c_str(), flags);
  if (fd < 0 || ::fsync(fd) != 0) {
    const std::string reason = std::strerror(errno);
    if (fd >= 0) ::close(fd);
    throw std::runtime_error("cannot flush " + path.string() + " to disk: " + reason);
  }
  ::close(fd);
}
}  // namespace

void replace_atomically(const std::filesystem::path& target,
                        const std::function<void(const std::filesystem::path&)>& write) {
  const std::filesystem::path temporary = target.string() + ".tmp";
  write(temporary);
  sync_to_disk(temporary, O_RDONLY);
  std::error_code error;
  std::filesystem::rename(temporary, target, error);
  if (error) {
    throw std::runtime_error("cannot replace " + target.string() + ": " + error.message());
  }
  const std::filesystem::path directory =
      target.has_parent_path() ? target.parent_path() : std::filesystem::path(".");
  sync_to_disk(directory, O_RDONLY | O_DIRECTORY);
}

}  // namespace suffusion
