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

void write_text_file(const std::string& path, const std::string& text);
// Renames a finished "<path>.partial" (or any `from`) onto `to`.
void move_into_place(const std::string& from, const std::string& to);

}  // namespace shipslosh::io
