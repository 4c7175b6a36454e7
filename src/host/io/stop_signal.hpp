// A graceful stop on SIGTERM or SIGINT (what a scheduler sends before it takes the node, and
// Ctrl-C): the handler only records the signal; the job loops poll `stop_requested()` between
// coupling steps, write a checkpoint and their partial results, and throw `RunInterrupted`. A
// second signal ends the process at once, as the default action would.
#pragma once

#include <stdexcept>
#include <string>

namespace shipslosh::io {

// Installs the handlers (idempotent). Before it, the signals keep their default action.
void install_stop_handlers();
// The signal received since the handlers were installed, or 0.
int stop_requested();
// "SIGTERM", "SIGINT", or "signal N".
std::string signal_name(int signal);

// Test hook, called by the jobs at every recorded sample: with
// SHIPSLOSH_TEST_SIGNAL_AFTER_SAMPLES=n the process sends itself SIGTERM at the n-th sample it
// records (counted over every run and sweep point of the process), so that a stop lands at a known
// place.
void count_sample_for_tests();
// Test hook: with SHIPSLOSH_TEST_CRASH_AFTER_SAMPLES=n a job ends the process abruptly after its
// sample n, as a kill would (no flush, no cleanup), so the resume path can be tested
// deterministically. -1 when unset.
long crash_after_samples_for_tests();

// Thrown by a job that stopped on a signal after saving what it needs to resume.
class RunInterrupted : public std::runtime_error {
public:
  RunInterrupted(int signal, const std::string& message)
      : std::runtime_error(message), signal_(signal) {}
  int signal() const { return signal_; }

private:
  int signal_;
};

} // namespace shipslosh::io
