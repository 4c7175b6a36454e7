// Runs the shipslosh executable (SHIPSLOSH_EXE) with arguments; stdout and stderr together.
#pragma once

#include "paths.hpp"

#include <sys/wait.h>

#include <cstdio>
#include <string>

namespace shipslosh::testing {

struct CliResult {
  int code;         // the exit code, -1 if the process did not exit normally
  std::string out;  // what it printed
};

inline CliResult run_cli(const std::string& args) {
  const std::string cmd = std::string(SHIPSLOSH_EXE) + " " + args + " 2>&1";
  std::FILE* p = popen(cmd.c_str(), "r");
  std::string out;
  char buf[4096];
  while (std::size_t n = std::fread(buf, 1, sizeof buf, p)) out.append(buf, n);
  const int status = pclose(p);
  return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, out};
}

}  // namespace shipslosh::testing
