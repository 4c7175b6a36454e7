#include "host/io/output_lock.hpp"

#include <fcntl.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <ctime>
#include <filesystem>
#include <string>

namespace shipslosh::io {

namespace {

std::string read_all(int fd) {
  std::string text;
  char buffer[512];
  ssize_t n = 0;
  while ((n = ::pread(fd, buffer, sizeof buffer, off_t(text.size()))) > 0)
    text.append(buffer, std::size_t(n));
  while (!text.empty() && text.back() == '\n')
    text.pop_back();
  return text;
}

std::string host_name() {
  char name[256] = {};
  if (::gethostname(name, sizeof name - 1) != 0)
    return "?";
  return name;
}

} // namespace

OutputLock::OutputLock(const std::string& dir, const std::string& holder_description)
    : path_(dir + "/shipslosh.lock") {
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (ec)
    throw std::runtime_error("cannot create the output folder " + dir + ": " + ec.message());
  // The holder may unlink the file as it ends: lock, then check that the path still names the
  // file locked, else try again on the new one.
  for (int attempt = 0; attempt < 100; ++attempt) {
    const int fd = ::open(path_.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
    if (fd < 0)
      throw std::runtime_error("cannot create " + path_ + ": " + std::strerror(errno));
    if (::flock(fd, LOCK_EX | LOCK_NB) != 0) {
      const int error = errno;
      std::string holder = error == EWOULDBLOCK ? read_all(fd) : std::string();
      ::close(fd);
      if (error != EWOULDBLOCK)
        throw std::runtime_error("cannot lock " + path_ + ": " + std::strerror(error));
      throw OutputBusy(dir + " is in use by another run (" +
                       (holder.empty() ? "starting" : holder) +
                       "); wait for it to end, stop it, or choose another --out");
    }
    struct stat opened {
    }, named{};
    if (::fstat(fd, &opened) == 0 && ::stat(path_.c_str(), &named) == 0 &&
        opened.st_ino == named.st_ino && opened.st_dev == named.st_dev) {
      fd_ = fd;
      break;
    }
    ::close(fd);
  }
  if (fd_ < 0)
    throw std::runtime_error("cannot lock " + path_ + ": it keeps being replaced");
  char stamp[32];
  const std::time_t now = std::time(nullptr);
  std::strftime(stamp, sizeof stamp, "%Y-%m-%dT%H:%M:%SZ", std::gmtime(&now));
  const std::string text = "process " + std::to_string(::getpid()) + " on " + host_name() + ", " +
                           holder_description + ", since " + stamp + "\n";
  // What the lock says is for the message of a refused run; the lock itself is the flock.
  if (::ftruncate(fd_, 0) != 0 ||
      ::pwrite(fd_, text.data(), text.size(), 0) != ssize_t(text.size())) {
    const int error = errno;
    ::unlink(path_.c_str());
    ::close(fd_);
    throw std::runtime_error("cannot write " + path_ + ": " + std::strerror(error));
  }
}

OutputLock::~OutputLock() {
  if (fd_ < 0)
    return;
  ::unlink(path_.c_str());
  ::close(fd_);
}

} // namespace shipslosh::io
