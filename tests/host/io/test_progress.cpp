#include "host/io/progress.hpp"

#include <catch2/catch_test_macros.hpp>

#include <cstdio>
#include <string>

using shipslosh::io::Progress;

TEST_CASE("durations read naturally", "[io][progress]") {
  CHECK(Progress::format_duration(4.25) == "4.2s");
  CHECK(Progress::format_duration(125) == "2m05s");
  CHECK(Progress::format_duration(7260) == "2h01m");
  CHECK(Progress::format_duration(-1) == "?");
}

TEST_CASE("progress to a file is plain lines with time, steps and time left", "[io][progress]") {
  std::FILE* f = std::tmpfile();
  REQUIRE(f);
  Progress p("tank x", 10.0, f, 0.0);
  p.update(2.5, 100);
  p.finish(10.0, 400);
  std::rewind(f);
  char buf[512] = {};
  const std::size_t n = std::fread(buf, 1, sizeof buf - 1, f);
  std::fclose(f);
  const std::string text(buf, n);
  CHECK(text.find('\r') == std::string::npos);
  CHECK(text.find("tank x: t = 2.5 / 10 s ( 25%), 100 steps") != std::string::npos);
  CHECK(text.find("400 steps") != std::string::npos);
  CHECK(text.find("left") != std::string::npos);
}
