#include "host/io/sealed_file.hpp"

#include "host/io/files.hpp"
#include "host/io/hdf5.hpp"

#include <cstdio>
#include <vector>

namespace shipslosh::io {

namespace {

constexpr const char* checksum_name = "checksum";

// Exceptions never cross HDF5's C callbacks: a callback keeps the first failure here and stops
// the iteration, and the caller throws it.
struct Fnv1a {
  std::uint64_t value = 0xcbf29ce484222325ull;
  std::string failure;
  void add(const void* data, std::size_t size) {
    const auto* bytes = static_cast<const unsigned char*>(data);
    for (std::size_t i = 0; i < size; ++i)
      value = (value ^ bytes[i]) * 0x100000001b3ull;
  }
  void add(const std::string& text) { add(text.data(), text.size() + 1); }
};

// The bytes of a dataset or attribute in the memory form of its stored type.
template <class Read>
void add_values(Fnv1a& hash, hid_t stored_type, hid_t space, const std::string& what, Read read) {
  H5Type type(H5Tget_native_type(stored_type, H5T_DIR_ASCEND), "get the native type of " + what);
  const hssize_t count = H5Sget_simple_extent_npoints(space);
  if (count < 0)
    throw_error("count the values of " + what);
  const int rank = H5Sget_simple_extent_ndims(space);
  std::vector<hsize_t> dims(std::size_t(rank > 0 ? rank : 0));
  if (rank > 0)
    H5Sget_simple_extent_dims(space, dims.data(), nullptr);
  hash.add(dims.data(), dims.size() * sizeof(hsize_t));
  std::vector<unsigned char> bytes(std::size_t(count) * H5Tget_size(type.get()));
  if (!bytes.empty())
    check(read(type.get(), bytes.data()), "read " + what);
  hash.add(bytes.data(), bytes.size());
}

void add_attribute(Fnv1a& hash, hid_t object, const char* name) {
  if (H5Iget_type(object) == H5I_GROUP && std::string(name) == checksum_name) {
    // Only the root's checksum is left out; other objects have none.
    char path[2] = {};
    if (H5Iget_name(object, path, sizeof path) == 1 && path[0] == '/')
      return;
  }
  hash.add(std::string("@") + name);
  H5Attribute attr(H5Aopen(object, name, H5P_DEFAULT), std::string("open attribute ") + name);
  H5Type type(H5Aget_type(attr.get()), std::string("get the type of ") + name);
  H5Space space(H5Aget_space(attr.get()), std::string("get the dataspace of ") + name);
  add_values(hash, type.get(), space.get(), name,
             [&](hid_t mem, void* out) { return H5Aread(attr.get(), mem, out); });
}

template <class Body> herr_t guarded(Fnv1a& hash, Body body) {
  try {
    body();
    return 0;
  } catch (const std::exception& e) {
    hash.failure = e.what();
    return -1;
  }
}

herr_t visit_attribute(hid_t object, const char* name, const H5A_info_t*, void* data) {
  auto& hash = *static_cast<Fnv1a*>(data);
  return guarded(hash, [&] { add_attribute(hash, object, name); });
}

void add_attributes(Fnv1a& hash, hid_t object) {
  hsize_t index = 0;
  const herr_t status =
      H5Aiterate2(object, H5_INDEX_NAME, H5_ITER_INC, &index, visit_attribute, &hash);
  if (!hash.failure.empty())
    throw Hdf5Error(hash.failure);
  check(status, "list the attributes");
}

void add_object(Fnv1a& hash, hid_t group, const char* name) {
  hash.add(std::string("/") + name);
  const hid_t object = H5Oopen(group, name, H5P_DEFAULT);
  if (object < 0)
    throw_error(std::string("open ") + name);
  try {
    add_attributes(hash, object);
    if (H5Iget_type(object) == H5I_DATASET) {
      H5Type type(H5Dget_type(object), std::string("get the type of ") + name);
      H5Space space(H5Dget_space(object), std::string("get the dataspace of ") + name);
      add_values(hash, type.get(), space.get(), name, [&](hid_t mem, void* out) {
        return H5Dread(object, mem, H5S_ALL, H5S_ALL, H5P_DEFAULT, out);
      });
    }
  } catch (...) {
    H5Oclose(object);
    throw;
  }
  H5Oclose(object);
}

herr_t visit_link(hid_t group, const char* name, const H5L_info_t*, void* data) {
  auto& hash = *static_cast<Fnv1a*>(data);
  return guarded(hash, [&] { add_object(hash, group, name); });
}

std::string hex(std::uint64_t value) {
  char text[17];
  std::snprintf(text, sizeof text, "%016llx", static_cast<unsigned long long>(value));
  return text;
}

} // namespace

std::uint64_t content_checksum(hid_t file) {
  Fnv1a hash;
  H5Group root(H5Gopen2(file, "/", H5P_DEFAULT), "open /");
  add_attributes(hash, root.get());
  const herr_t status = H5Lvisit(root.get(), H5_INDEX_NAME, H5_ITER_INC, visit_link, &hash);
  if (!hash.failure.empty())
    throw Hdf5Error(hash.failure);
  check(status, "list the objects");
  return hash.value;
}

void seal(const std::string& path) {
  H5File file = open_file_write(path);
  const std::uint64_t sum = content_checksum(file.get());
  {
    H5Group root(H5Gopen2(file.get(), "/", H5P_DEFAULT), "open /");
    write_string_attribute(root.get(), checksum_name, hex(sum));
  }
  file.close("close " + path);
}

namespace {

herr_t open_link(hid_t group, const char* name, const H5L_info_t* info, void* data) {
  if (info->type != H5L_TYPE_HARD)
    return 0;
  const hid_t object = H5Oopen(group, name, H5P_DEFAULT);
  if (object < 0) {
    *static_cast<std::string*>(data) = name;
    return -1;
  }
  H5Oclose(object);
  return 0;
}

} // namespace

std::string structure_problem(const std::string& path) {
  try {
    H5File file = open_file_read(path);
    H5Group root(H5Gopen2(file.get(), "/", H5P_DEFAULT), "open /");
    std::string failed;
    if (H5Lvisit(root.get(), H5_INDEX_NAME, H5_ITER_INC, open_link, &failed) < 0)
      return error_message("open /" + failed);
  } catch (const Hdf5Error& e) {
    return e.what();
  }
  return "";
}

void write_sealed_file(const std::string& path, const std::function<void(hid_t file)>& write) {
  const std::string partial = path + ".partial";
  try {
    H5File file = create_file(partial);
    write(file.get());
    file.close("close " + partial);
    seal(partial);
    move_into_place(partial, path);
  } catch (...) {
    std::remove(partial.c_str());
    throw;
  }
}

std::string seal_problem(const std::string& path) {
  if (H5Fis_hdf5(path.c_str()) <= 0) {
    H5Eclear2(H5E_DEFAULT);
    return "not an HDF5 file (truncated, damaged or foreign)";
  }
  try {
    H5File file = open_file_read(path);
    H5Group root(H5Gopen2(file.get(), "/", H5P_DEFAULT), "open /");
    if (H5Aexists(root.get(), checksum_name) <= 0)
      return "it carries no checksum (not written by this shipslosh)";
    const std::string stored = read_string_attribute(root.get(), checksum_name);
    if (stored != hex(content_checksum(file.get())))
      return "its content does not match its checksum (damaged)";
  } catch (const Hdf5Error& e) {
    return std::string("it cannot be read (") + e.what() + ")";
  }
  return "";
}

} // namespace shipslosh::io
