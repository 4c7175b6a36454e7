#include "host/io/files.hpp"

#include <sys/resource.h>
#include <sys/stat.h>
#include <sys/statvfs.h>

#include <cerrno>
#include <cstdio>
#include <cstring>

namespace shipslosh::io {

void require_room(const std::string& path, unsigned long long bytes) {
  // The metadata a flush of appended rows or a new snapshot adds is a few kB; the margin is
  // generous so that the writes that follow the check cannot run out part-way.
  const unsigned long long needed = bytes + bytes / 4 + 64ULL * 1024;
  struct stat file {};
  const unsigned long long size =
      ::stat(path.c_str(), &file) == 0 ? (unsigned long long)(file.st_size) : 0;
  struct rlimit limit {};
  if (::getrlimit(RLIMIT_FSIZE, &limit) == 0 && limit.rlim_cur != RLIM_INFINITY &&
      size + needed > (unsigned long long)(limit.rlim_cur))
    throw IoError("cannot write " + path +
                  ": File too large (the next write would take it to about " +
                  std::to_string(size + needed) + " bytes, past the file-size limit of " +
                  std::to_string((unsigned long long)(limit.rlim_cur)) + " bytes, ulimit -f)");
  const auto slash = path.find_last_of('/');
  const std::string dir = slash == std::string::npos ? "."
                          : slash == 0               ? "/"
                                                     : path.substr(0, slash);
  struct statvfs fs {};
  if (::statvfs(dir.c_str(), &fs) != 0) {
    const int error = errno;
    throw IoError("cannot write " + path + ": " + std::strerror(error));
  }
  const unsigned long long free_bytes = (unsigned long long)(fs.f_bavail) * fs.f_frsize;
  if (free_bytes < needed)
    throw IoError("cannot write " + path + ": No space left on device (" +
                  std::to_string(free_bytes) + " bytes free, the next write needs about " +
                  std::to_string(needed) + ")");
}

void write_text_file(const std::string& path, const std::string& text) {
  const std::string partial = path + ".partial";
  std::FILE* f = std::fopen(partial.c_str(), "w");
  if (f == nullptr)
    throw IoError("cannot create " + partial + ": " + std::strerror(errno));
  const bool written = std::fwrite(text.data(), 1, text.size(), f) == text.size();
  int error = written ? 0 : errno;
  // fclose writes what the buffer still holds: its failure is a failed write as well.
  if (std::fclose(f) != 0 && error == 0)
    error = errno;
  if (!written || error != 0) {
    std::remove(partial.c_str());
    throw IoError("cannot write " + partial + ": " + std::strerror(error != 0 ? error : EIO));
  }
  move_into_place(partial, path);
}

void move_into_place(const std::string& from, const std::string& to) {
  if (std::rename(from.c_str(), to.c_str()) != 0) {
    const int error = errno;
    throw IoError("cannot rename " + from + " to " + to + ": " + std::strerror(error));
  }
}

} // namespace shipslosh::io
