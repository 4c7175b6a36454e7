#include "host/io/hdf5.hpp"

#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstring>

namespace shipslosh::io {

namespace {

// The most telling line of HDF5's error stack: the system's message when a read or write of the
// file failed, else the innermost description.
std::string quoted_after(const std::string& text, const std::string& key) {
  const auto at = text.find(key + " = '");
  if (at == std::string::npos)
    return "";
  const auto start = at + key.size() + 4;
  return text.substr(start, text.find('\'', start) - start);
}

struct Reason {
  std::string file, message;
};

herr_t collect_reason(unsigned, const H5E_error2_t* error, void* data) {
  auto& reason = *static_cast<Reason*>(data);
  const std::string desc = error->desc ? error->desc : "";
  const std::string system = quoted_after(desc, "error message");
  if (!system.empty()) {
    reason = {quoted_after(desc, "filename"), system};
    return 1; // the system's message: the cause
  }
  if (reason.message.empty())
    reason.message = desc;
  return 0;
}

} // namespace

std::string error_message(const std::string& what) {
  Reason reason;
  H5Ewalk2(H5E_DEFAULT, H5E_WALK_UPWARD, collect_reason, &reason);
  H5Eclear2(H5E_DEFAULT);
  std::string text = "HDF5: cannot " + what;
  if (!reason.file.empty() && what.find(reason.file) == std::string::npos)
    text += " in " + reason.file;
  if (!reason.message.empty())
    text += ": " + reason.message;
  return text;
}

void throw_error(const std::string& what) { throw Hdf5Error(error_message(what)); }

void prepare_library() {
  H5dont_atexit();
  H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
}

void check(herr_t status, const std::string& what) {
  if (status < 0)
    throw_error(what);
}

namespace {

// A failed open or create of `path`. HDF5's stack does not always keep the system's reason (a
// folder removed meanwhile reads "can't retrieve stat info"): the folder itself then says it.
// `folder_access` is what the call needs of the folder: search to open, write as well to create.
[[noreturn]] void throw_file_error(const std::string& path, const std::string& what,
                                   int folder_access) {
  const auto slash = path.find_last_of('/');
  const std::string dir =
      slash == std::string::npos ? "." : path.substr(0, std::max<std::size_t>(slash, 1));
  if (::access(dir.c_str(), folder_access) != 0) {
    const int error = errno;
    H5Eclear2(H5E_DEFAULT);
    throw Hdf5Error("HDF5: cannot " + what + ": " + std::strerror(error));
  }
  throw_error(what);
}

hid_t checked_file(hid_t id, const std::string& path, const std::string& what) {
  if (id < 0)
    throw_file_error(path, what, X_OK);
  return id;
}

} // namespace

H5File create_file(const std::string& path) {
  H5PropertyList fapl(H5Pcreate(H5P_FILE_ACCESS), "create a file-access property list");
  // Oldest format that has what we use: files stay readable by h5py and older tools.
  check(H5Pset_libver_bounds(fapl.get(), H5F_LIBVER_EARLIEST, H5F_LIBVER_LATEST),
        "set the library version bounds");
  const std::string what = "create '" + path + "'";
  const hid_t id = H5Fcreate(path.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, fapl.get());
  if (id < 0)
    throw_file_error(path, what, W_OK | X_OK);
  return H5File(id, what);
}

H5File open_file_read(const std::string& path) {
  const std::string what = "open '" + path + "'";
  return H5File(checked_file(H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT), path, what), what);
}

H5File open_file_write(const std::string& path) {
  const std::string what = "open '" + path + "' for writing";
  return H5File(checked_file(H5Fopen(path.c_str(), H5F_ACC_RDWR, H5P_DEFAULT), path, what), what);
}

bool exists(hid_t file, const std::string& path) {
  // Check each component: H5Lexists fails on a path whose parent is missing.
  std::string partial;
  std::size_t start = 1;
  while (start <= path.size()) {
    const std::size_t end = path.find('/', start);
    partial = path.substr(0, end);
    if (H5Lexists(file, partial.c_str(), H5P_DEFAULT) <= 0)
      return false;
    if (end == std::string::npos)
      break;
    start = end + 1;
  }
  return true;
}

H5Group require_group(hid_t file, const std::string& path) {
  if (path == "/")
    return H5Group(H5Gopen2(file, "/", H5P_DEFAULT), "open /");
  std::size_t start = 1;
  while (true) {
    const std::size_t end = path.find('/', start);
    const std::string partial = path.substr(0, end);
    if (H5Lexists(file, partial.c_str(), H5P_DEFAULT) <= 0) {
      H5Group g(H5Gcreate2(file, partial.c_str(), H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT),
                "create group " + partial);
    }
    if (end == std::string::npos)
      break;
    start = end + 1;
  }
  return H5Group(H5Gopen2(file, path.c_str(), H5P_DEFAULT), "open group " + path);
}

namespace {
std::string parent_of(const std::string& path) {
  const auto slash = path.find_last_of('/');
  return slash == 0 ? "/" : path.substr(0, slash);
}
} // namespace

void write_string_attribute(hid_t object, const std::string& name, const std::string& value) {
  H5Type type(H5Tcopy(H5T_C_S1), "copy the string type");
  check(H5Tset_size(type.get(), value.empty() ? 1 : value.size()), "size a string type");
  check(H5Tset_strpad(type.get(), H5T_STR_NULLPAD), "pad a string type");
  H5Space space(H5Screate(H5S_SCALAR), "create a scalar dataspace");
  if (H5Aexists(object, name.c_str()) > 0)
    check(H5Adelete(object, name.c_str()), "replace " + name);
  H5Attribute attr(
      H5Acreate2(object, name.c_str(), type.get(), space.get(), H5P_DEFAULT, H5P_DEFAULT),
      "create attribute " + name);
  const char empty = '\0';
  check(H5Awrite(attr.get(), type.get(), value.empty() ? &empty : value.data()),
        "write attribute " + name);
}

void write_real_attribute(hid_t object, const std::string& name, double value) {
  H5Space space(H5Screate(H5S_SCALAR), "create a scalar dataspace");
  if (H5Aexists(object, name.c_str()) > 0)
    check(H5Adelete(object, name.c_str()), "replace " + name);
  H5Attribute attr(
      H5Acreate2(object, name.c_str(), H5T_IEEE_F64LE, space.get(), H5P_DEFAULT, H5P_DEFAULT),
      "create attribute " + name);
  check(H5Awrite(attr.get(), H5T_NATIVE_DOUBLE, &value), "write attribute " + name);
}

std::string read_string_attribute(hid_t object, const std::string& name) {
  H5Attribute attr(H5Aopen(object, name.c_str(), H5P_DEFAULT), "open attribute " + name);
  H5Type type(H5Aget_type(attr.get()), "get the type of " + name);
  if (H5Tis_variable_str(type.get()) > 0)
    throw Hdf5Error("HDF5: variable-length string " + name);
  const std::size_t size = H5Tget_size(type.get());
  std::string value(size, '\0');
  check(H5Aread(attr.get(), type.get(), value.data()), "read attribute " + name);
  while (!value.empty() && value.back() == '\0')
    value.pop_back();
  return value;
}

double read_real_attribute(hid_t object, const std::string& name) {
  H5Attribute attr(H5Aopen(object, name.c_str(), H5P_DEFAULT), "open attribute " + name);
  double v = 0;
  check(H5Aread(attr.get(), H5T_NATIVE_DOUBLE, &v), "read attribute " + name);
  return v;
}

void write_dataset(hid_t file, const std::string& path, const std::vector<hsize_t>& shape,
                   const double* data, const std::string& units, const std::string& description) {
  require_group(file, parent_of(path));
  H5Space space(H5Screate_simple(int(shape.size()), shape.data(), nullptr), "create a dataspace");
  H5Dataset ds(H5Dcreate2(file, path.c_str(), H5T_IEEE_F64LE, space.get(), H5P_DEFAULT, H5P_DEFAULT,
                          H5P_DEFAULT),
               "create dataset " + path);
  check(H5Dwrite(ds.get(), H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, data),
        "write " + path);
  write_string_attribute(ds.get(), "units", units);
  if (!description.empty())
    write_string_attribute(ds.get(), "description", description);
}

void write_string_dataset(hid_t file, const std::string& path, const std::string& value,
                          const std::string& description) {
  require_group(file, parent_of(path));
  H5Type type(H5Tcopy(H5T_C_S1), "copy the string type");
  check(H5Tset_size(type.get(), value.empty() ? 1 : value.size()), "size a string type");
  H5Space space(H5Screate(H5S_SCALAR), "create a scalar dataspace");
  H5Dataset ds(H5Dcreate2(file, path.c_str(), type.get(), space.get(), H5P_DEFAULT, H5P_DEFAULT,
                          H5P_DEFAULT),
               "create dataset " + path);
  const char empty = '\0';
  check(H5Dwrite(ds.get(), type.get(), H5S_ALL, H5S_ALL, H5P_DEFAULT,
                 value.empty() ? &empty : value.data()),
        "write " + path);
  write_string_attribute(ds.get(), "units", "");
  if (!description.empty())
    write_string_attribute(ds.get(), "description", description);
}

bool is_string_dataset(hid_t file, const std::string& path) {
  H5Dataset ds(H5Dopen2(file, path.c_str(), H5P_DEFAULT), "open dataset " + path);
  const hid_t type = H5Dget_type(ds.get());
  if (type < 0)
    throw Hdf5Error("HDF5: cannot get the type of " + path);
  const bool text = H5Tget_class(type) == H5T_STRING;
  H5Tclose(type);
  return text;
}

std::vector<double> read_dataset(hid_t file, const std::string& path, std::vector<hsize_t>& shape) {
  H5Dataset ds(H5Dopen2(file, path.c_str(), H5P_DEFAULT), "open dataset " + path);
  H5Space space(H5Dget_space(ds.get()), "get the dataspace of " + path);
  const int rank = H5Sget_simple_extent_ndims(space.get());
  if (rank < 0)
    throw Hdf5Error("HDF5: cannot get the rank of " + path);
  shape.assign(rank, 0);
  H5Sget_simple_extent_dims(space.get(), shape.data(), nullptr);
  hsize_t n = 1;
  for (auto s : shape)
    n *= s;
  std::vector<double> data(n);
  if (n > 0)
    check(H5Dread(ds.get(), H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, data.data()),
          "read " + path);
  return data;
}

ExtendibleDataset::ExtendibleDataset(hid_t file, const std::string& path, hsize_t columns,
                                     const std::string& units, hsize_t chunk_rows)
    : columns_(columns), one_dimensional_(columns == 1) {
  require_group(file, parent_of(path));
  const int rank = one_dimensional_ ? 1 : 2;
  const hsize_t initial[2] = {0, columns};
  const hsize_t maximum[2] = {H5S_UNLIMITED, columns};
  const hsize_t chunk[2] = {chunk_rows, columns};
  H5Space space(H5Screate_simple(rank, initial, maximum), "create a dataspace for " + path);
  H5PropertyList dcpl(H5Pcreate(H5P_DATASET_CREATE), "create a dataset property list");
  check(H5Pset_chunk(dcpl.get(), rank, chunk), "chunk " + path);
  dataset_ = H5Dataset(H5Dcreate2(file, path.c_str(), H5T_IEEE_F64LE, space.get(), H5P_DEFAULT,
                                  dcpl.get(), H5P_DEFAULT),
                       "create dataset " + path);
  write_string_attribute(dataset_.get(), "units", units);
}

ExtendibleDataset ExtendibleDataset::open_existing(hid_t file, const std::string& path,
                                                   hsize_t columns, hsize_t keep_rows) {
  ExtendibleDataset d;
  d.columns_ = columns;
  d.one_dimensional_ = columns == 1;
  d.dataset_ = H5Dataset(H5Dopen2(file, path.c_str(), H5P_DEFAULT), "open dataset " + path);
  H5Space space(H5Dget_space(d.dataset_.get()), "get the dataspace of " + path);
  hsize_t dims[2] = {0, 0};
  H5Sget_simple_extent_dims(space.get(), dims, nullptr);
  if (dims[0] < keep_rows)
    throw Hdf5Error("HDF5: " + path + " holds fewer rows than the checkpoint needs");
  const hsize_t new_size[2] = {keep_rows, columns};
  check(H5Dset_extent(d.dataset_.get(), new_size), "cut " + path);
  d.rows_ = keep_rows;
  return d;
}

void ExtendibleDataset::append(const double* data, hsize_t rows) {
  if (rows == 0)
    return;
  const int rank = one_dimensional_ ? 1 : 2;
  const hsize_t new_size[2] = {rows_ + rows, columns_};
  check(H5Dset_extent(dataset_.get(), new_size), "extend a time series");
  H5Space file_space(H5Dget_space(dataset_.get()), "get a dataspace");
  const hsize_t start[2] = {rows_, 0};
  const hsize_t count[2] = {rows, columns_};
  check(H5Sselect_hyperslab(file_space.get(), H5S_SELECT_SET, start, nullptr, count, nullptr),
        "select rows");
  H5Space mem_space(H5Screate_simple(rank, count, nullptr), "create a memory dataspace");
  check(H5Dwrite(dataset_.get(), H5T_NATIVE_DOUBLE, mem_space.get(), file_space.get(), H5P_DEFAULT,
                 data),
        "append rows");
  rows_ += rows;
}

} // namespace shipslosh::io
