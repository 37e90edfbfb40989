// Small RAII and attribute helpers over the HDF5 C API, private to common/.
#pragma once

#include <hdf5.h>

#include <cstdint>
#include <string>
#include <utility>
#include <vector>

namespace suffusion::h5 {

// Owns one HDF5 identifier and closes it with the matching H5?close.
class Handle {
 public:
  using Closer = herr_t (*)(hid_t);
  Handle() = default;
  Handle(hid_t id, Closer closer) : id_(id), closer_(closer) {}
  Handle(Handle&& other) noexcept { *this = std::move(other); }
  Handle& operator=(Handle&& other) noexcept {
    std::swap(id_, other.id_);
    std::swap(closer_, other.closer_);
    return *this;
  }
  Handle(const Handle&) = delete;
  Handle& operator=(const Handle&) = delete;
  ~Handle() { reset(); }

  hid_t get() const { return id_; }
  bool valid() const { return id_ >= 0; }
  hid_t release() { return std::exchange(id_, H5I_INVALID_HID); }
  void reset() {
    if (id_ >= 0 && closer_) closer_(id_);
    id_ = H5I_INVALID_HID;
  }

 private:
  hid_t id_ = H5I_INVALID_HID;
  Closer closer_ = nullptr;
};

// Throws std::runtime_error("<what>: <HDF5's innermost message>") when id < 0 / status < 0.
hid_t check(hid_t id, const std::string& what);
void check_status(herr_t status, const std::string& what);

// HDF5 prints its error stack to stderr by default; suffusion reports errors itself.
void silence_error_printing();

// `userblock_bytes`: bytes before the HDF5 content that HDF5 leaves alone (0, or a power of 2 >= 512).
Handle create_file(const std::string& path, bool truncate, hsize_t userblock_bytes = 0);
Handle open_file(const std::string& path, bool writable);
Handle create_group(hid_t parent, const std::string& name);  // tracks link creation order
Handle open_group(hid_t parent, const std::string& name);
Handle open_dataset(hid_t parent, const std::string& name);

void write_attribute(hid_t object, const std::string& name, const std::string& value);
void write_attribute(hid_t object, const std::string& name, std::int64_t value);
void write_attribute(hid_t object, const std::string& name, std::uint64_t value);
void write_attribute(hid_t object, const std::string& name, double value);

bool has_attribute(hid_t object, const std::string& name);
// Whether `object` has an attribute `name` of type class `type_class` (H5T_INTEGER, H5T_STRING, ...).
bool has_attribute_of_class(hid_t object, const std::string& name, H5T_class_t type_class);
std::string read_text_attribute(hid_t object, const std::string& name);
std::int64_t read_integer_attribute(hid_t object, const std::string& name);
std::uint64_t read_unsigned_attribute(hid_t object, const std::string& name);
double read_real_attribute(hid_t object, const std::string& name);

// Names of the links in a group, in creation order when it is tracked, else by name.
std::vector<std::string> link_names(hid_t group);

}  // namespace suffusion::h5
