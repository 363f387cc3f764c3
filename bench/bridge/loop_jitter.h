#pragma once

#include <vector>

namespace femservo {
namespace bench {

/// Period statistics of a periodic loop, in microseconds.
struct PeriodStats {
  double median_us{}, p99_us{}, p999_us{}, max_us{}, mean_us{};
  long samples{}, late{};  // late: period > 1.5 x nominal
};

PeriodStats Summarise(std::vector<double> periods_us, double nominal_us);

/// Runs a loop at `period_s` for `duration_s` with clock_nanosleep
/// (CLOCK_MONOTONIC, TIMER_ABSTIME), calling `work` each cycle, and returns
/// the measured wake-to-wake periods. `cpu` >= 0 pins the loop thread.
/// If `fifo`, tries SCHED_FIFO (reports through *fifo_applied).
/// If `latencies_us` is given, it receives each wake-up's lateness (wake-up
/// time minus the scheduled time), in microseconds.
std::vector<double> RunPeriodicLoop(double period_s, double duration_s, int cpu, bool fifo,
                                    bool* fifo_applied, void (*work)(void*), void* arg,
                                    std::vector<double>* latencies_us = nullptr);

}  // namespace bench
}  // namespace femservo
