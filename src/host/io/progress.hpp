// Progress of a long run: on a terminal, one line rewritten in place a few times a second;
// otherwise (CI logs, files) a plain line every `plain_interval` seconds.
#pragma once

#include <chrono>
#include <cstdio>
#include <string>

namespace shipslosh::io {

class Progress {
public:
  Progress(std::string label, double end_time, std::FILE* stream = stderr,
           double plain_interval = 10.0, std::string unit = "s", std::string what = "steps");
  void update(double sim_time, long steps);
  void finish(double sim_time, long steps);
  static std::string format_duration(double seconds);

private:
  void print(double sim_time, long steps, bool final_line);
  std::string label_, unit_, what_;
  double end_time_;
  std::FILE* stream_;
  bool terminal_;
  double interval_;
  std::chrono::steady_clock::time_point start_, last_;
};

} // namespace shipslosh::io
