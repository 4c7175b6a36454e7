#include "host/io/stop_signal.hpp"

#include <signal.h>
#include <unistd.h>

#include <csignal>
#include <cstdlib>

namespace shipslosh::io {

namespace {

volatile std::sig_atomic_t received = 0;

extern "C" void on_stop_signal(int signal) {
  if (received != 0) {
    // The second signal: stop now, with the status the default action gives.
    ::signal(signal, SIG_DFL);
    ::raise(signal);
    ::_exit(128 + signal);
  }
  received = signal;
  static const char note[] =
      "shipslosh: stopping after the current step (a second signal stops at once)\n";
  // write(2) is async-signal-safe; its result does not matter here.
  [[maybe_unused]] const ssize_t n = ::write(STDERR_FILENO, note, sizeof note - 1);
}

} // namespace

void install_stop_handlers() {
  struct sigaction action {};
  action.sa_handler = on_stop_signal;
  sigemptyset(&action.sa_mask);
  // Interrupted writes resume: a signal must never turn into a failed write.
  action.sa_flags = SA_RESTART;
  sigaction(SIGTERM, &action, nullptr);
  sigaction(SIGINT, &action, nullptr);
}

int stop_requested() { return received; }

long crash_after_samples_for_tests() {
  const char* setting = std::getenv("SHIPSLOSH_TEST_CRASH_AFTER_SAMPLES");
  return setting ? std::atol(setting) : -1;
}

void count_sample_for_tests() {
  static const char* setting = std::getenv("SHIPSLOSH_TEST_SIGNAL_AFTER_SAMPLES");
  static const long after = setting ? std::atol(setting) : -1;
  static long samples = 0;
  if (after >= 0 && ++samples == after)
    ::raise(SIGTERM);
}

std::string signal_name(int signal) {
  switch (signal) {
  case SIGTERM:
    return "SIGTERM";
  case SIGINT:
    return "SIGINT";
  default:
    return "signal " + std::to_string(signal);
  }
}

} // namespace shipslosh::io
