// A small RAII layer over the HDF5 C API (HDF5 does not support its C++ API in
// thread-safe or parallel builds). Handles are move-only and close themselves; every failing call
// throws.
#pragma once

#include <hdf5.h>

#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace shipslosh::io {

class Hdf5Error : public std::runtime_error {
public:
  using std::runtime_error::runtime_error;
};

// Throws Hdf5Error "HDF5: cannot <what>", with the reason HDF5's error stack gives (for a failed
// write, the system's: "No space left on device", "File too large").
[[noreturn]] void throw_error(const std::string& what);
// The same message without throwing (and the error stack cleared).
std::string error_message(const std::string& what);
// Call first in main: HDF5 reports through exceptions, not by printing its error stack, and does
// not close files at exit (HDF5 1.10 crashes there on a file whose close failed, as on a full disk:
// every file is closed by its handle instead).
void prepare_library();

template <herr_t (*Close)(hid_t)> class H5Handle {
public:
  H5Handle() = default;
  explicit H5Handle(hid_t id, const std::string& what) : id_(id) {
    if (id_ < 0)
      throw_error(what);
  }
  ~H5Handle() { reset(); }
  H5Handle(H5Handle&& o) noexcept : id_(std::exchange(o.id_, -1)) {}
  H5Handle& operator=(H5Handle&& o) noexcept {
    if (this != &o) {
      reset();
      id_ = std::exchange(o.id_, -1);
    }
    return *this;
  }
  H5Handle(const H5Handle&) = delete;
  H5Handle& operator=(const H5Handle&) = delete;
  hid_t get() const { return id_; }
  explicit operator bool() const { return id_ >= 0; }
  void reset() {
    if (id_ >= 0)
      Close(id_);
    id_ = -1;
  }
  // Closes and says whether HDF5 could (a file's last metadata is written here).
  void close(const std::string& what) {
    const herr_t status = id_ >= 0 ? Close(id_) : 0;
    id_ = -1;
    if (status < 0)
      throw_error(what);
  }

private:
  hid_t id_ = -1;
};

using H5File = H5Handle<H5Fclose>;
using H5Group = H5Handle<H5Gclose>;
using H5Dataset = H5Handle<H5Dclose>;
using H5Space = H5Handle<H5Sclose>;
using H5Type = H5Handle<H5Tclose>;
using H5Attribute = H5Handle<H5Aclose>;
using H5PropertyList = H5Handle<H5Pclose>;

void check(herr_t status, const std::string& what);

H5File create_file(const std::string& path); // truncates
H5File open_file_read(const std::string& path);
H5File open_file_write(const std::string& path);
// Opens the group at an absolute path, creating missing parents.
H5Group require_group(hid_t file, const std::string& path);
bool exists(hid_t file, const std::string& path);

void write_string_attribute(hid_t object, const std::string& name, const std::string& value);
void write_real_attribute(hid_t object, const std::string& name, double value);
std::string read_string_attribute(hid_t object, const std::string& name);
double read_real_attribute(hid_t object, const std::string& name);

// A contiguous double dataset of the given shape (row-major), with its `units` attribute.
void write_dataset(hid_t file, const std::string& path, const std::vector<hsize_t>& shape,
                   const double* data, const std::string& units,
                   const std::string& description = "");
// A scalar string dataset (BEMIO stores names and "infinite" depth this way).
void write_string_dataset(hid_t file, const std::string& path, const std::string& value,
                          const std::string& description = "");
// Reads a double dataset; `shape` receives its extent.
std::vector<double> read_dataset(hid_t file, const std::string& path, std::vector<hsize_t>& shape);
// Whether a dataset holds text (BEMIO's "infinite" water depth) rather than numbers.
bool is_string_dataset(hid_t file, const std::string& path);

// A 1-D or 2-D (rows x columns) double dataset that grows along its first axis.
class ExtendibleDataset {
public:
  ExtendibleDataset(hid_t file, const std::string& path, hsize_t columns, const std::string& units,
                    hsize_t chunk_rows = 512);
  // Opens an existing series and cuts it to `keep_rows` rows (to continue a run from a checkpoint).
  static ExtendibleDataset open_existing(hid_t file, const std::string& path, hsize_t columns,
                                         hsize_t keep_rows);
  // Appends `rows` rows stored contiguously in `data`.
  void append(const double* data, hsize_t rows);
  hsize_t rows() const { return rows_; }

private:
  ExtendibleDataset() = default;
  H5Dataset dataset_;
  hsize_t columns_ = 1;
  hsize_t rows_ = 0;
  bool one_dimensional_ = true;
};

} // namespace shipslosh::io
