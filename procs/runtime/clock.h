#pragma once
/// @file
/// Time for femservo processes: the wall clock, or a simulated clock driven
/// by the SIM_CLOCK channel (as ROS /clock), or a manual clock for tests.
///
/// Time is in microseconds since the Unix epoch (`utime`, as on the wire);
/// the simulated clock counts from whatever its driver publishes.

#include <chrono>
#include <condition_variable>
#include <cstdint>
#include <mutex>

#include "procs/runtime/stop_token.h"

namespace femservo {

class Clock {
 public:
  virtual ~Clock() = default;
  /// Current time, us.
  virtual int64_t NowUtime() const = 0;
  /// Sleeps until NowUtime() >= utime or a stop request; false when stopped.
  virtual bool SleepUntil(int64_t utime, StopToken& stop) = 0;
  /// Whether time is simulated (then periods and overruns are in simulated time).
  virtual bool is_simulated() const = 0;
  /// Blocks until the clock has a time (a simulated clock: its first
  /// SIM_CLOCK message); false when stopped first.
  virtual bool WaitUntilStarted(StopToken& stop) { return !stop.stop_requested(); }
  double NowSeconds() const { return 1e-6 * static_cast<double>(NowUtime()); }
};

/// CLOCK_REALTIME for stamps; sleeps on the monotonic clock so a wall-clock
/// step (NTP) does not stall a loop.
class WallClock final : public Clock {
 public:
  int64_t NowUtime() const override;
  bool SleepUntil(int64_t utime, StopToken& stop) override;
  bool is_simulated() const override { return false; }
};

/// Time set from outside: by SIM_CLOCK messages (see SimClockSubscriber) or by
/// a test. Never goes backwards: an older time is ignored.
class SimClock final : public Clock {
 public:
  explicit SimClock(int64_t start_utime = 0) : now_(start_utime) {}
  int64_t NowUtime() const override;
  bool SleepUntil(int64_t utime, StopToken& stop) override;
  bool is_simulated() const override { return true; }
  bool WaitUntilStarted(StopToken& stop) override;
  /// Sets the time (ignored if older than the current one) and wakes sleepers.
  void Set(int64_t utime);
  /// Whether any time was received yet.
  bool started() const;
  /// For deterministic tests: waits until a thread sleeps in SleepUntil having
  /// seen the latest Set(); false on timeout (wall seconds).
  bool WaitUntilSleeping(double timeout);
  /// Waits until NowUtime() >= utime, at most `timeout` wall seconds, whatever
  /// any stop request (for a loop that must still run down after a stop while
  /// time goes on, and give up if it does not). True when the time was reached.
  bool WaitFor(int64_t utime, double timeout);
  /// The driver's simulated seconds per wall second, from its SIM_CLOCK
  /// messages (sim_clock_t.time_factor); 0 until one says it.
  double time_factor() const;
  void set_time_factor(double time_factor);

 private:
  mutable std::mutex mutex_;
  std::condition_variable cv_;
  std::condition_variable sleeping_cv_;
  bool sleeping_ = false;  // a sleeper has seen the latest time and waits for more
  int64_t now_;
  bool started_ = false;
  double time_factor_ = 0.0;
};

/// Monotonic seconds (CLOCK_MONOTONIC), for measuring periods and ages on
/// this host whatever the Clock.
double MonotonicSeconds();

/// CLOCK_REALTIME in us.
int64_t WallUtime();

/// CPU time of the calling thread (CLOCK_THREAD_CPUTIME_ID), s.
double ThreadCpuSeconds();

}  // namespace femservo
