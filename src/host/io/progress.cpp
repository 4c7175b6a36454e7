#include "host/io/progress.hpp"

#include <unistd.h>

#include <cmath>

namespace shipslosh::io {

Progress::Progress(std::string label, double end_time, std::FILE* stream, double plain_interval,
                   std::string unit, std::string what)
    : label_(std::move(label)), unit_(std::move(unit)), what_(std::move(what)), end_time_(end_time),
      stream_(stream), terminal_(isatty(fileno(stream)) != 0),
      interval_(terminal_ ? 0.25 : plain_interval), start_(std::chrono::steady_clock::now()),
      last_(start_) {}

std::string Progress::format_duration(double s) {
  char buf[32];
  if (!std::isfinite(s) || s < 0)
    return "?";
  const long total = std::lround(s);
  if (total >= 3600)
    std::snprintf(buf, sizeof buf, "%ldh%02ldm", total / 3600, (total / 60) % 60);
  else if (total >= 60)
    std::snprintf(buf, sizeof buf, "%ldm%02lds", total / 60, total % 60);
  else
    std::snprintf(buf, sizeof buf, "%.1fs", s);
  return buf;
}

void Progress::print(double sim_time, long steps, bool final_line) {
  const auto now = std::chrono::steady_clock::now();
  const double wall = std::chrono::duration<double>(now - start_).count();
  const double frac = end_time_ > 0 ? sim_time / end_time_ : 1;
  const double left = frac > 0 ? wall * (1 - frac) / frac : NAN;
  std::fprintf(stream_, "%s%s: %s%.4g / %.4g%s%s (%3.0f%%), %ld %s, wall %s, left %s%s",
               terminal_ ? "\r" : "", label_.c_str(), unit_ == "s" ? "t = " : "", sim_time,
               end_time_, unit_.empty() ? "" : " ", unit_.c_str(), 100 * frac, steps, what_.c_str(),
               format_duration(wall).c_str(), final_line ? "0s" : format_duration(left).c_str(),
               terminal_ && !final_line ? "   " : "\n");
  std::fflush(stream_);
}

void Progress::update(double sim_time, long steps) {
  const auto now = std::chrono::steady_clock::now();
  if (std::chrono::duration<double>(now - last_).count() < interval_)
    return;
  last_ = now;
  print(sim_time, steps, false);
}

void Progress::finish(double sim_time, long steps) { print(sim_time, steps, true); }

} // namespace shipslosh::io
