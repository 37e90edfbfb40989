#include "run_file_seal.hpp"

#include <zlib.h>

#include <array>
#include <cstdio>
#include <fstream>
#include <string>
#include <vector>

#include "suffusion/common/run_file.hpp"

namespace suffusion::run_file_seal {

namespace {

constexpr char magic[] = "suffusion run file\n";

struct Content {
  std::uint32_t crc = 0;
  std::uint64_t bytes = 0;
};

// The CRC-32 and length of everything after the header.
Content content_of(std::istream& in) {
  in.seekg(static_cast<std::streamoff>(header_bytes));
  Content content;
  content.crc = static_cast<std::uint32_t>(crc32_z(0L, Z_NULL, 0));
  std::vector<char> buffer(std::size_t{1} << 20);
  while (in) {
    in.read(buffer.data(), static_cast<std::streamsize>(buffer.size()));
    const auto got = static_cast<std::size_t>(in.gcount());
    content.crc = static_cast<std::uint32_t>(
        crc32_z(content.crc, reinterpret_cast<const Bytef*>(buffer.data()), got));
    content.bytes += got;
  }
  return content;
}

std::array<char, header_bytes> header_of(const Content& content) {
  std::array<char, header_bytes> header{};
  std::snprintf(header.data(), header.size(), "%scrc32 %08x\nbytes %llu\n", magic,
                static_cast<unsigned>(content.crc), static_cast<unsigned long long>(content.bytes));
  return header;
}

}  // namespace

void seal(const std::filesystem::path& file) {
  std::fstream io(file, std::ios::in | std::ios::out | std::ios::binary);
  if (!io) throw std::runtime_error("cannot reopen " + file.string() + " to seal it");
  const Content content = content_of(io);
  io.clear();
  const std::array<char, header_bytes> header = header_of(content);
  io.seekp(0);
  io.write(header.data(), static_cast<std::streamsize>(header.size()));
  io.flush();
  if (!io) throw std::runtime_error("cannot write the header of " + file.string());
}

void verify(const std::filesystem::path& file) {
  const std::string name = file.string();
  std::error_code error;
  const auto status = std::filesystem::status(file, error);
  if (status.type() == std::filesystem::file_type::not_found) throw RunFileError("run file " + name + " does not exist");
  if (status.type() != std::filesystem::file_type::regular) {
    throw RunFileError(name + " is not a regular file; a run file is an HDF5 file written by suffusion");
  }
  std::ifstream in(file, std::ios::binary);
  if (!in) throw RunFileError("cannot read run file " + name);
  std::array<char, header_bytes> header{};
  in.read(header.data(), static_cast<std::streamsize>(header.size()));
  const std::string text(header.data(), static_cast<std::size_t>(in.gcount()));
  unsigned crc = 0;
  unsigned long long bytes = 0;
  if (text.rfind(magic, 0) != 0 ||
      std::sscanf(text.c_str() + sizeof magic - 1, "crc32 %8x\nbytes %llu\n", &crc, &bytes) != 2) {
    throw RunFileError(name + " has no run-file header: it was not written by suffusion " +
                       "(or by a version before run-file schema 2, which wrote no checksum), or its " +
                       "first bytes are damaged");
  }
  in.clear();
  const Content content = content_of(in);
  if (content.bytes != bytes) {
    throw RunFileError(name + " is damaged: " + std::to_string(content.bytes) + " bytes follow its header, which " +
                       "records " + std::to_string(bytes) + " (truncated or appended to since it was written)");
  }
  if (content.crc != crc) {
    char detail[96];
    std::snprintf(detail, sizeof detail, "its CRC-32 is %08x, its header records %08x",
                  static_cast<unsigned>(content.crc), crc);
    throw RunFileError(name + " is damaged: " + detail + " (changed since it was written)");
  }
  if (header != header_of(content)) {  // its padding too: every byte of the file is checked
    throw RunFileError(name + " is damaged: its header holds other bytes than the seal writes");
  }
}

}  // namespace suffusion::run_file_seal
