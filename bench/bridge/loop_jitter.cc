#include "bench/bridge/loop_jitter.h"

#include <pthread.h>
#include <sched.h>
#include <time.h>

#include <algorithm>
#include <cmath>
#include <thread>

namespace femservo {
namespace bench {
namespace {

double Now() {
  timespec t{};
  clock_gettime(CLOCK_MONOTONIC, &t);
  return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
}

void AddNs(timespec* t, long ns) {
  t->tv_nsec += ns;
  while (t->tv_nsec >= 1000000000L) {
    t->tv_nsec -= 1000000000L;
    ++t->tv_sec;
  }
}

double Quantile(const std::vector<double>& sorted, double q) {
  if (sorted.empty()) return 0.0;
  const size_t i = std::min(sorted.size() - 1, static_cast<size_t>(std::floor(q * sorted.size())));
  return sorted[i];
}

}  // namespace

PeriodStats Summarise(std::vector<double> us, double nominal_us) {
  PeriodStats s;
  s.samples = static_cast<long>(us.size());
  if (us.empty()) return s;
  double sum = 0.0;
  for (double v : us) {
    sum += v;
    if (v > 1.5 * nominal_us) ++s.late;
  }
  std::sort(us.begin(), us.end());
  s.mean_us = sum / us.size();
  s.median_us = Quantile(us, 0.5);
  s.p99_us = Quantile(us, 0.99);
  s.p999_us = Quantile(us, 0.999);
  s.max_us = us.back();
  return s;
}

std::vector<double> RunPeriodicLoop(double period_s, double duration_s, int cpu, bool fifo,
                                    bool* fifo_applied, void (*work)(void*), void* arg,
                                    std::vector<double>* latencies_us) {
  std::vector<double> periods;
  periods.reserve(static_cast<size_t>(duration_s / period_s) + 16);
  if (latencies_us) latencies_us->reserve(periods.capacity());
  bool applied = false;
  std::thread loop([&] {
    if (cpu >= 0) {
      cpu_set_t set;
      CPU_ZERO(&set);
      CPU_SET(cpu, &set);
      pthread_setaffinity_np(pthread_self(), sizeof(set), &set);
    }
    if (fifo) {
      sched_param param{};
      param.sched_priority = 80;
      applied = pthread_setschedparam(pthread_self(), SCHED_FIFO, &param) == 0;
    }
    const long period_ns = static_cast<long>(std::llround(period_s * 1e9));
    timespec next{};
    clock_gettime(CLOCK_MONOTONIC, &next);
    double previous = Now();
    const double end = previous + duration_s;
    while (true) {
      AddNs(&next, period_ns);
      clock_nanosleep(CLOCK_MONOTONIC, TIMER_ABSTIME, &next, nullptr);
      const double now = Now();
      periods.push_back((now - previous) * 1e6);
      // After a stall, restart the schedule from now rather than firing a
      // burst of catch-up cycles (which would hide the stall in the median).
      const double behind = now - (static_cast<double>(next.tv_sec) + 1e-9 * next.tv_nsec);
      if (latencies_us) latencies_us->push_back(behind * 1e6);
      if (behind > period_s) clock_gettime(CLOCK_MONOTONIC, &next);
      previous = now;
      if (work) work(arg);
      if (now >= end) break;
    }
  });
  loop.join();
  if (fifo_applied) *fifo_applied = applied;
  return periods;
}

}  // namespace bench
}  // namespace femservo
