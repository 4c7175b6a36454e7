// STREAM-like triad a = b + s c on the default execution space: the memory bandwidth the
// benchmarks compare the sloshing core against (docs/benchmarks.md: each figure against a limit
// measured in the same run).
#pragma once

namespace shipslosh {

// Best-of-`repeats` triad bandwidth in GB/s (three arrays of n doubles moved per pass).
double measure_triad_bandwidth(long n, int repeats);

} // namespace shipslosh
