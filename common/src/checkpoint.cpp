#include "suffusion/common/checkpoint.hpp"

#include <stdexcept>

#include "checkpoint_io.hpp"
#include "h5_util.hpp"

namespace suffusion {

namespace {

constexpr std::uint64_t fnv_offset = 14695981039346656037ull;
constexpr std::uint64_t fnv_prime = 1099511628211ull;

void mix(std::uint64_t& hash, const void* data, std::size_t bytes) {
  const auto* p = static_cast<const unsigned char*>(data);
  for (std::size_t k = 0; k < bytes; ++k) hash = (hash ^ p[k]) * fnv_prime;
}

template <class T>
void mix_array(std::uint64_t& hash, const std::string& name, const std::vector<T>& values) {
  mix(hash, name.data(), name.size());
  const std::uint64_t count = values.size();
  mix(hash, &count, sizeof count);
  mix(hash, values.data(), values.size() * sizeof(T));
}

template <class T>
void write_array(hid_t group, const std::string& name, hid_t type, const std::vector<T>& values) {
  const hsize_t count = values.size();
  h5::Handle space(h5::check(H5Screate_simple(1, &count, nullptr), "dataspace"), H5Sclose);
  h5::Handle dataset(h5::check(H5Dcreate2(group, name.c_str(), type, space.get(), H5P_DEFAULT,
                                          H5P_DEFAULT, H5P_DEFAULT),
                               "creating checkpoint array " + name),
                     H5Dclose);
  if (count > 0) {
    h5::check_status(H5Dwrite(dataset.get(), type, H5S_ALL, H5S_ALL, H5P_DEFAULT, values.data()),
                     "writing checkpoint array " + name);
  }
}

template <class T>
std::map<std::string, std::vector<T>> read_arrays(hid_t parent, const std::string& group_name,
                                                  hid_t type) {
  h5::Handle group = h5::open_group(parent, group_name);
  std::map<std::string, std::vector<T>> arrays;
  for (const std::string& name : h5::link_names(group.get())) {
    h5::Handle dataset = h5::open_dataset(group.get(), name);
    h5::Handle space(h5::check(H5Dget_space(dataset.get()), "dataspace"), H5Sclose);
    const hssize_t count = H5Sget_simple_extent_npoints(space.get());
    std::vector<T> values(static_cast<std::size_t>(count));
    if (count > 0) {
      h5::check_status(H5Dread(dataset.get(), type, H5S_ALL, H5S_ALL, H5P_DEFAULT, values.data()),
                       "reading checkpoint array " + name);
    }
    arrays.emplace(name, std::move(values));
  }
  return arrays;
}

}  // namespace

std::uint64_t checksum(const Checkpoint& checkpoint) {
  std::uint64_t hash = fnv_offset;
  mix(hash, &checkpoint.step, sizeof checkpoint.step);
  mix(hash, &checkpoint.time_s, sizeof checkpoint.time_s);
  mix(hash, &checkpoint.series_rows, sizeof checkpoint.series_rows);
  for (const auto& [name, values] : checkpoint.reals) mix_array(hash, name, values);
  for (const auto& [name, values] : checkpoint.integers) mix_array(hash, name, values);
  return hash;
}

namespace h5 {

void write_checkpoint_group(hid_t parent, const char* name, const Checkpoint& checkpoint) {
  Handle root = create_group(parent, name);
  Handle reals = create_group(root.get(), "reals");
  for (const auto& [array, values] : checkpoint.reals) {
    write_array(reals.get(), array, H5T_NATIVE_DOUBLE, values);
  }
  Handle integers = create_group(root.get(), "integers");
  for (const auto& [array, values] : checkpoint.integers) {
    write_array(integers.get(), array, H5T_NATIVE_INT64, values);
  }
  write_attribute(root.get(), "step", checkpoint.step);
  write_attribute(root.get(), "time_s", checkpoint.time_s);
  write_attribute(root.get(), "series_rows", checkpoint.series_rows);
  write_attribute(root.get(), "checksum", checksum(checkpoint));
}

std::optional<Checkpoint> read_checkpoint_group(hid_t parent, const char* name) {
  if (H5Lexists(parent, name, H5P_DEFAULT) <= 0) return std::nullopt;
  try {
    Handle root = open_group(parent, name);
    Checkpoint checkpoint;
    checkpoint.step = read_integer_attribute(root.get(), "step");
    checkpoint.time_s = read_real_attribute(root.get(), "time_s");
    checkpoint.series_rows = read_unsigned_attribute(root.get(), "series_rows");
    checkpoint.reals = read_arrays<double>(root.get(), "reals", H5T_NATIVE_DOUBLE);
    checkpoint.integers = read_arrays<std::int64_t>(root.get(), "integers", H5T_NATIVE_INT64);
    if (read_unsigned_attribute(root.get(), "checksum") != checksum(checkpoint)) {
      throw std::runtime_error("checksum mismatch");
    }
    return checkpoint;
  } catch (const std::runtime_error& error) {
    throw std::runtime_error(std::string("checkpoint is damaged (") + error.what() + ")");
  }
}

}  // namespace h5

}  // namespace suffusion
