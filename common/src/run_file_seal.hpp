// The seal of a run file: its first 512 bytes are an HDF5 user block (HDF5 skips it) holding a
// text header with the CRC-32 and length of the rest, written after every commit, before the
// file is renamed into place. A reader checks it before HDF5 parses a byte, so a changed,
// truncated or foreign file is refused with what is wrong, and a damaged heap or object header
// is never followed.
//
//   suffusion run file
//   crc32 1c291ca3
//   bytes 48213
#pragma once

#include <cstdint>
#include <filesystem>

namespace suffusion::run_file_seal {

inline constexpr std::uint64_t header_bytes = 512;  // the HDF5 user block: a power of 2, >= 512

// Writes the header of `file`, whose HDF5 content starts after header_bytes.
void seal(const std::filesystem::path& file);

// Throws RunFileError when `file` is not a regular file, has no header, or its content does not
// match the header.
void verify(const std::filesystem::path& file);

}  // namespace suffusion::run_file_seal
