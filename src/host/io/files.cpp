#include "host/io/files.hpp"

#include <cerrno>
#include <cstdio>
#include <cstring>

namespace shipslosh::io {

void write_text_file(const std::string& path, const std::string& text) {
  const std::string partial = path + ".partial";
  std::FILE* f = std::fopen(partial.c_str(), "w");
  if (f == nullptr) throw IoError("cannot create " + partial + ": " + std::strerror(errno));
  const bool written = std::fwrite(text.data(), 1, text.size(), f) == text.size();
  int error = written ? 0 : errno;
  // fclose writes what the buffer still holds: its failure is a failed write as well.
  if (std::fclose(f) != 0 && error == 0) error = errno;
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

}  // namespace shipslosh::io
