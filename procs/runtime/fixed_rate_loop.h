#pragma once
/// @file
/// A loop that runs a body at a fixed period on a Clock, measures the real
/// period and the body time, and counts overruns instead of bursting to catch up.

#include <atomic>
#include <cstdint>
#include <functional>

#include "procs/runtime/clock.h"
#include "procs/runtime/stop_token.h"

namespace femservo {

/// Statistics of a FixedRateLoop, readable from other threads (e.g. HEARTBEAT).
struct LoopStats {
  std::atomic<int64_t> ticks{0};
  /// Periods missed: a tick that starts a whole period or more after its deadline.
  std::atomic<int64_t> overruns{0};
  /// Worst body time (s) since the last TakeWindow().
  std::atomic<double> worst_body{0.0};
  /// Ticks since the last TakeWindow().
  std::atomic<int64_t> window_ticks{0};

  struct Window {
    int64_t ticks;
    double worst_body;
  };
  /// Returns and resets the windowed figures.
  Window TakeWindow();
};

class FixedRateLoop {
 public:
  /// `period` in s, > 0. The clock and token must outlive the loop.
  FixedRateLoop(Clock& clock, double period, StopToken& stop);

  /// Calls body(now_utime, dt) once per period until a stop request, where dt
  /// is the measured time since the previous tick (s; the nominal period on the
  /// first tick). When a tick ends a whole period or more after the next
  /// deadline, the missed deadlines are skipped and counted as overruns, and the
  /// loop resumes at the next deadline in the future (same phase): no burst.
  void Run(const std::function<void(int64_t now_utime, double dt)>& body);

  LoopStats& stats() { return stats_; }
  double period() const { return period_; }

 private:
  Clock& clock_;
  double period_;
  StopToken& stop_;
  LoopStats stats_;
};

}  // namespace femservo
