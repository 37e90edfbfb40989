#include "h5_util.hpp"

#include <stdexcept>
#include <vector>

namespace suffusion::h5 {

namespace {

herr_t innermost(unsigned, const H5E_error2_t* error, void* client) {
  auto* message = static_cast<std::string*>(client);
  if (message->empty() && error->desc) *message = error->desc;
  return 0;
}

std::string last_error() {
  std::string message;
  H5Ewalk2(H5E_DEFAULT, H5E_WALK_UPWARD, innermost, &message);
  return message.empty() ? "unknown HDF5 error" : message;
}

// Attributes are replaced if present, so writers may update them (wall_seconds).
Handle recreate_attribute(hid_t object, const std::string& name, hid_t type, hid_t space) {
  if (H5Aexists(object, name.c_str()) > 0) {
    check_status(H5Adelete(object, name.c_str()), "deleting attribute " + name);
  }
  return {check(H5Acreate2(object, name.c_str(), type, space, H5P_DEFAULT, H5P_DEFAULT),
                "creating attribute " + name),
          H5Aclose};
}

template <class T>
void write_scalar(hid_t object, const std::string& name, hid_t type, T value) {
  Handle space(check(H5Screate(H5S_SCALAR), "scalar space"), H5Sclose);
  Handle attribute = recreate_attribute(object, name, type, space.get());
  check_status(H5Awrite(attribute.get(), type, &value), "writing attribute " + name);
}

Handle open_attribute(hid_t object, const std::string& name) {
  return {check(H5Aopen(object, name.c_str(), H5P_DEFAULT), "opening attribute '" + name + "'"),
          H5Aclose};
}

template <class T>
T read_scalar(hid_t object, const std::string& name, hid_t type) {
  Handle attribute = open_attribute(object, name);
  T value{};
  check_status(H5Aread(attribute.get(), type, &value), "reading attribute " + name);
  return value;
}

}  // namespace

hid_t check(hid_t id, const std::string& what) {
  if (id < 0) throw std::runtime_error(what + ": " + last_error());
  return id;
}

void check_status(herr_t status, const std::string& what) {
  if (status < 0) throw std::runtime_error(what + ": " + last_error());
}

void silence_error_printing() { H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr); }

Handle create_file(const std::string& path, bool truncate, hsize_t userblock_bytes) {
  silence_error_printing();
  Handle create(check(H5Pcreate(H5P_FILE_CREATE), "file creation list"), H5Pclose);
  if (userblock_bytes > 0) check_status(H5Pset_userblock(create.get(), userblock_bytes), "user block");
  return {check(H5Fcreate(path.c_str(), truncate ? H5F_ACC_TRUNC : H5F_ACC_EXCL, create.get(),
                          H5P_DEFAULT),
                "cannot create HDF5 file " + path),
          H5Fclose};
}

Handle open_file(const std::string& path, bool writable) {
  silence_error_printing();
  return {check(H5Fopen(path.c_str(), writable ? H5F_ACC_RDWR : H5F_ACC_RDONLY, H5P_DEFAULT),
                "cannot open HDF5 file " + path),
          H5Fclose};
}

Handle create_group(hid_t parent, const std::string& name) {
  Handle plist(check(H5Pcreate(H5P_GROUP_CREATE), "group property list"), H5Pclose);
  check_status(H5Pset_link_creation_order(plist.get(), H5P_CRT_ORDER_TRACKED | H5P_CRT_ORDER_INDEXED),
               "link creation order");
  return {check(H5Gcreate2(parent, name.c_str(), H5P_DEFAULT, plist.get(), H5P_DEFAULT),
                "creating group " + name),
          H5Gclose};
}

Handle open_group(hid_t parent, const std::string& name) {
  return {check(H5Gopen2(parent, name.c_str(), H5P_DEFAULT), "opening group '" + name + "'"),
          H5Gclose};
}

Handle open_dataset(hid_t parent, const std::string& name) {
  return {check(H5Dopen2(parent, name.c_str(), H5P_DEFAULT), "opening dataset '" + name + "'"),
          H5Dclose};
}

void write_attribute(hid_t object, const std::string& name, const std::string& value) {
  Handle type(check(H5Tcopy(H5T_C_S1), "string type"), H5Tclose);
  check_status(H5Tset_size(type.get(), H5T_VARIABLE), "string size");
  check_status(H5Tset_cset(type.get(), H5T_CSET_UTF8), "string encoding");
  const char* text = value.c_str();
  write_scalar(object, name, type.get(), text);
}

void write_attribute(hid_t object, const std::string& name, std::int64_t value) {
  write_scalar(object, name, H5T_NATIVE_INT64, value);
}

void write_attribute(hid_t object, const std::string& name, std::uint64_t value) {
  write_scalar(object, name, H5T_NATIVE_UINT64, value);
}

void write_attribute(hid_t object, const std::string& name, double value) {
  write_scalar(object, name, H5T_NATIVE_DOUBLE, value);
}

bool has_attribute(hid_t object, const std::string& name) {
  return H5Aexists(object, name.c_str()) > 0;
}

bool has_attribute_of_class(hid_t object, const std::string& name, H5T_class_t type_class) {
  if (!has_attribute(object, name)) return false;
  Handle attribute(H5Aopen(object, name.c_str(), H5P_DEFAULT), H5Aclose);
  if (!attribute.valid()) return false;
  Handle type(H5Aget_type(attribute.get()), H5Tclose);
  return type.valid() && H5Tget_class(type.get()) == type_class;
}

std::string read_text_attribute(hid_t object, const std::string& name) {
  Handle attribute = open_attribute(object, name);
  Handle stored(check(H5Aget_type(attribute.get()), "attribute type"), H5Tclose);
  if (H5Tget_class(stored.get()) != H5T_STRING) {
    throw std::runtime_error("attribute '" + name + "' is not text");
  }
  Handle type(check(H5Tcopy(H5T_C_S1), "string type"), H5Tclose);
  check_status(H5Tset_cset(type.get(), H5Tget_cset(stored.get())), "string encoding");
  if (H5Tis_variable_str(stored.get()) > 0) {
    check_status(H5Tset_size(type.get(), H5T_VARIABLE), "string size");
    char* text = nullptr;
    check_status(H5Aread(attribute.get(), type.get(), &text), "reading attribute " + name);
    std::string value = text ? text : "";
    H5free_memory(text);
    return value;
  }
  const std::size_t size = H5Tget_size(stored.get());
  check_status(H5Tset_size(type.get(), size + 1), "string size");
  std::vector<char> buffer(size + 1, '\0');
  check_status(H5Aread(attribute.get(), type.get(), buffer.data()), "reading attribute " + name);
  return buffer.data();
}

std::int64_t read_integer_attribute(hid_t object, const std::string& name) {
  return read_scalar<std::int64_t>(object, name, H5T_NATIVE_INT64);
}

std::uint64_t read_unsigned_attribute(hid_t object, const std::string& name) {
  return read_scalar<std::uint64_t>(object, name, H5T_NATIVE_UINT64);
}

double read_real_attribute(hid_t object, const std::string& name) {
  return read_scalar<double>(object, name, H5T_NATIVE_DOUBLE);
}

std::vector<std::string> link_names(hid_t group) {
  H5G_info_t info;
  check_status(H5Gget_info(group, &info), "group info");
  Handle plist(check(H5Gget_create_plist(group), "group property list"), H5Pclose);
  unsigned order = 0;
  check_status(H5Pget_link_creation_order(plist.get(), &order), "link creation order");
  const H5_index_t index = (order & H5P_CRT_ORDER_INDEXED) ? H5_INDEX_CRT_ORDER : H5_INDEX_NAME;
  std::vector<std::string> names;
  for (hsize_t k = 0; k < info.nlinks; ++k) {
    const ssize_t length =
        H5Lget_name_by_idx(group, ".", index, H5_ITER_INC, k, nullptr, 0, H5P_DEFAULT);
    check_status(static_cast<herr_t>(length < 0 ? -1 : 0), "link name");
    std::string name(static_cast<std::size_t>(length), '\0');
    H5Lget_name_by_idx(group, ".", index, H5_ITER_INC, k, name.data(), name.size() + 1,
                       H5P_DEFAULT);
    names.push_back(name);
  }
  return names;
}

}  // namespace suffusion::h5
