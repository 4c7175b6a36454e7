// Runs the shipslosh executable (SHIPSLOSH_EXE) with arguments; stdout and stderr together.
#pragma once

#include "paths.hpp"

#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <string>
#include <thread>
#include <utility>

namespace shipslosh::testing {

struct CliResult {
  int code;        // the exit code, -1 if the process did not exit normally
  std::string out; // what it printed
};

// `environment`: assignments put before the command ("NAME=value ").
inline CliResult run_cli(const std::string& args, const std::string& environment = "") {
  const std::string cmd = environment + std::string(SHIPSLOSH_EXE) + " " + args + " 2>&1";
  std::FILE* p = popen(cmd.c_str(), "r");
  std::string out;
  char buf[4096];
  while (std::size_t n = std::fread(buf, 1, sizeof buf, p))
    out.append(buf, n);
  const int status = pclose(p);
  return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, out};
}

// Starts `shipslosh ARGS` in the background, its output into `log`; returns its process id.
inline pid_t spawn_cli(const std::string& args, const std::string& log) {
  const std::string cmd = "exec " + std::string(SHIPSLOSH_EXE) + " " + args + " > " + log + " 2>&1";
  const pid_t pid = fork();
  if (pid == 0) {
    execl("/bin/sh", "sh", "-c", cmd.c_str(), static_cast<char*>(nullptr));
    _exit(127);
  }
  return pid;
}

// Waits up to `seconds` for the process to end: its exit code, 128 + the signal that ended it,
// or -1 when it is still running (then it is killed).
inline int wait_cli(pid_t pid, double seconds) {
  const auto end = std::chrono::steady_clock::now() + std::chrono::duration<double>(seconds);
  int status = 0;
  while (std::chrono::steady_clock::now() < end) {
    if (waitpid(pid, &status, WNOHANG) == pid)
      return WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  kill(pid, SIGKILL);
  waitpid(pid, &status, 0);
  return -1;
}

// Waits up to `seconds`; a process still running then gets SIGTERM and 10 s to stop (exit 4
// from a job that checkpointed). Returns as wait_cli.
inline int wait_cli_or_stop(pid_t pid, double seconds) {
  int status = 0;
  const auto end = std::chrono::steady_clock::now() + std::chrono::duration<double>(seconds);
  while (std::chrono::steady_clock::now() < end) {
    if (waitpid(pid, &status, WNOHANG) == pid)
      return WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  kill(pid, SIGTERM);
  return wait_cli(pid, 10);
}

// A shipslosh in the background (spawn_cli) that is killed and reaped if it is still running
// when it goes out of scope: a test that stops early never leaves a run behind.
class Child {
public:
  Child(const std::string& args, const std::string& log) : pid_(spawn_cli(args, log)) {}
  ~Child() {
    if (pid_ > 0) {
      kill(pid_, SIGKILL);
      waitpid(pid_, nullptr, 0);
    }
  }
  Child(const Child&) = delete;
  Child& operator=(const Child&) = delete;
  pid_t pid() const { return pid_; }
  // As wait_cli and wait_cli_or_stop; the process is reaped either way.
  int wait(double seconds) { return wait_cli(release(), seconds); }
  int wait_or_stop(double seconds) { return wait_cli_or_stop(release(), seconds); }

private:
  pid_t release() { return std::exchange(pid_, -1); }
  pid_t pid_;
};

// Polls until `condition()` holds or `seconds` pass; whether it held.
template <class Condition> bool wait_for(Condition condition, double seconds) {
  const auto end = std::chrono::steady_clock::now() + std::chrono::duration<double>(seconds);
  while (std::chrono::steady_clock::now() < end) {
    if (condition())
      return true;
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  return condition();
}

} // namespace shipslosh::testing
