// Checkpoints: one HDF5 file per job, written whole and sealed (io::write_sealed_file), so a kill
// or a failed write while it is written leaves the previous one. A checkpoint is a tree of
// records (lists of numbers) under named groups; each state type writes and reads its own
// group here, once, and a job composes them.
#pragma once

#include "host/ship/cummins.hpp"
#include "kernels/slosh/api.hpp"

#include <hdf5.h>

#include <functional>
#include <memory>
#include <string>
#include <vector>

namespace shipslosh::checkpoint {

// Writes records under one group of a checkpoint being written.
class Writer {
public:
  Writer(hid_t file, std::string group);
  Writer at(const std::string& subgroup) const;
  void put(const std::string& name, const std::vector<double>& values) const;
  void put(const std::string& name, const double* values, std::size_t count) const;
  void put(const std::string& name, double value) const { put(name, &value, 1); }

private:
  hid_t file_;
  std::string group_;
};

// Reads the records of one group. A record that is missing or of the wrong length is refused as
// config::InputError naming the checkpoint and the record (another version wrote the file).
class Reader {
public:
  Reader(hid_t file, std::string file_name, std::string group);
  Reader at(const std::string& subgroup) const;
  std::vector<double> list(const std::string& name) const;
  void into(const std::string& name, double* out, std::size_t count) const; // exactly `count`
  double scalar(const std::string& name) const;
  long integer(const std::string& name) const;

private:
  hid_t file_;
  std::string file_name_, group_;
};

// A whole checkpoint for the case `case_yaml`: `fill` writes its records from the root.
void write_file(const std::string& path, const std::string& case_yaml,
                const std::function<void(const Writer&)>& fill);

// A checkpoint opened for reading, with the case it was written for.
class File {
public:
  explicit File(const std::string& path);
  ~File();
  File(File&&) noexcept;
  File& operator=(File&&) noexcept;
  const std::string& case_yaml() const { return case_yaml_; }
  Reader root() const;

private:
  struct Handle;
  std::unique_ptr<Handle> handle_;
  std::string path_, case_yaml_;
};

// Resuming (`--resume`), checked before any file is touched: the checkpoint must exist and be
// intact (first call), then belong to the same case and have intact partial results beside it
// (second call). Both throw config::InputError naming the file.
void require_checkpoint(const std::string& checkpoint_path, const std::string& result_file);
void require_resumable(const std::string& checkpoint_path, const std::string& result_file,
                       const std::string& checkpoint_case, const std::string& case_yaml);

// Each state type's records.
void save(const Writer& out, const slosh::SloshState& state);
void load(const Reader& in, slosh::SloshState& state);
void save(const Writer& out, const ship::CumminsIntegrator::State& state);
void load(const Reader& in, ship::CumminsIntegrator::State& state);

} // namespace shipslosh::checkpoint
