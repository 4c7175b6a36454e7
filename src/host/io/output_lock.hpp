// One run per output folder. A job holds DIR/shipslosh.lock, an flock(2)ed file that names its
// process, from before it writes anything until it ends. The kernel drops the lock when the
// process dies however it dies, so a lock file left by a killed run is free and is taken over;
// a live holder makes a second run fail before it touches the folder.
#pragma once

#include <stdexcept>
#include <string>

namespace shipslosh::io {

class OutputBusy : public std::runtime_error {
public:
  using std::runtime_error::runtime_error;
};

class OutputLock {
public:
  // Creates `dir` if needed and takes its lock; throws OutputBusy naming the holder, or
  // std::runtime_error when the lock file cannot be made.
  OutputLock(const std::string& dir, const std::string& holder_description);
  ~OutputLock();
  OutputLock(const OutputLock&) = delete;
  OutputLock& operator=(const OutputLock&) = delete;
  const std::string& path() const { return path_; }

private:
  std::string path_;
  int fd_ = -1;
};

} // namespace shipslosh::io
