#pragma once
/// @file
/// What every femservo benchmark binary needs: this thread's CPU time (the
/// one-core cost on a shared, noisy host) and order statistics.

#include <algorithm>
#include <vector>

#include <time.h>

namespace femservo::bench {

/// CPU time of the calling thread, microseconds.
inline double ThreadCpuUs() {
  timespec ts;
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return 1e6 * static_cast<double>(ts.tv_sec) + 1e-3 * static_cast<double>(ts.tv_nsec);
}

/// CPU time of the calling thread, milliseconds.
inline double ThreadCpuMs() { return 1e-3 * ThreadCpuUs(); }

/// The p-quantile (0..1) of v, nearest rank. Precondition: v not empty.
inline double Quantile(std::vector<double> v, double p) {
  std::sort(v.begin(), v.end());
  return v[static_cast<size_t>(p * static_cast<double>(v.size() - 1) + 0.5)];
}

inline double Median(std::vector<double> v) { return Quantile(std::move(v), 0.5); }

/// Arithmetic mean. Precondition: v not empty.
inline double Mean(const std::vector<double>& v) {
  double sum = 0.0;
  for (double x : v) sum += x;
  return sum / static_cast<double>(v.size());
}

}  // namespace femservo::bench
