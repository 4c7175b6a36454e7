// The command line: version, help of every subcommand, exit codes.
#include "host/jobs/run_info.hpp"

#include <catch2/catch_test_macros.hpp>

#include <sys/wait.h>
#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <string>

namespace {
struct Result {
  int code;
  std::string out;
};
Result run(const std::string& args) {
  const std::string cmd = std::string(SHIPSLOSH_EXE) + " " + args + " 2>&1";
  std::FILE* p = popen(cmd.c_str(), "r");
  std::string out;
  char buf[4096];
  while (std::size_t n = std::fread(buf, 1, sizeof buf, p)) out.append(buf, n);
  const int status = pclose(p);
  return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, out};
}
}  // namespace

TEST_CASE("the version flag names the project, Kokkos and the backends", "[cli]") {
  const Result r = run("--version");
  CHECK(r.code == 0);
  CHECK(r.out.find("shipslosh 0.") != std::string::npos);
  CHECK(r.out.find("Kokkos " + shipslosh::jobs::kokkos_version()) != std::string::npos);
  CHECK(r.out.find(shipslosh::jobs::enabled_backends()) != std::string::npos);
}

TEST_CASE("every subcommand has help", "[cli]") {
  for (const char* cmd : {"tank", "hydro", "run", "sweep", "bench"}) {
    INFO(cmd);
    const Result r = run(std::string(cmd) + " --help");
    CHECK(r.code == 0);
    CHECK(r.out.find("--threads") != std::string::npos);
    if (std::string(cmd) != "bench") {
      CHECK(r.out.find("--set") != std::string::npos);
      CHECK(r.out.find("--out") != std::string::npos);
    }
  }
}

TEST_CASE("usage errors exit with code 2", "[cli]") {
  CHECK(run("").code == 2);
  CHECK(run("no-such-job").code == 2);
  CHECK(run("tank").code == 2);
  CHECK(run("tank x.yaml --threads 0").code == 2);
}
