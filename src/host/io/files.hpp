// Files written whole and put in place atomically: under "<path>.partial", checked, then renamed,
// so a reader sees the old file or the new one, never a part. Every failure throws IoError naming
// the file and the system's reason, and leaves no partial file behind.
#pragma once

#include <stdexcept>
#include <string>

namespace shipslosh::io {

class IoError : public std::runtime_error {
public:
  using std::runtime_error::runtime_error;
};

// Refuses (IoError naming the file and the limit) a write of about `bytes` more to `path` that
// the filesystem's free space or the process's file-size limit (RLIMIT_FSIZE, `ulimit -f`) could
// not take with a margin for HDF5's metadata. Called before the writes to a file that must stay
// consistent with its checkpoint (the partial results), so that a full disk ends a run between
// two writes rather than inside one.
void require_room(const std::string& path, unsigned long long bytes);

void write_text_file(const std::string& path, const std::string& text);
// Renames a finished "<path>.partial" (or any `from`) onto `to`.
void move_into_place(const std::string& from, const std::string& to);

} // namespace shipslosh::io
