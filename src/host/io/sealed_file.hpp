// HDF5 files that are read back later (checkpoints, the hull's database) carry a checksum of
// their whole content as the root attribute "checksum", so that a truncated, damaged or foreign
// file is recognised and refused (or recomputed) instead of used.
#pragma once

#include <hdf5.h>

#include <cstdint>
#include <functional>
#include <string>

namespace shipslosh::io {

// FNV-1a over every group, dataset (name, shape, values) and attribute in name order, except the
// root's "checksum" itself.
std::uint64_t content_checksum(hid_t file);
// Adds the checksum to a finished file (before it is moved into place).
void seal(const std::string& path);
// Writes a file whole: `write` fills "<path>.partial", which is closed, sealed and renamed onto
// `path`. On any failure the partial file is removed and the previous `path` (the last good
// checkpoint) stays as it was.
void write_sealed_file(const std::string& path, const std::function<void(hid_t file)>& write);
// "" when `path` opens as HDF5, carries a checksum and its content matches it; otherwise what is
// wrong, in words ("not an HDF5 file", "no checksum", "the checksum does not match").
std::string seal_problem(const std::string& path);

// "" when every object of the HDF5 file at `path` can be opened (its headers, not its data);
// otherwise what is wrong. A file whose write failed part-way (a full disk) fails this: HDF5 1.10
// does not order its metadata writes so that an interrupted write leaves a consistent file.
std::string structure_problem(const std::string& path);

} // namespace shipslosh::io
