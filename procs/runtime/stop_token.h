#pragma once
/// @file
/// A stop request that wakes every sleeping loop at once.

#include <atomic>
#include <chrono>
#include <condition_variable>
#include <mutex>

namespace femservo {

/// Set once (by a signal, a test, or a fatal error); threads that sleep on it
/// wake immediately, so a process stops well within 100 ms.
class StopToken {
 public:
  void RequestStop();
  bool stop_requested() const { return stop_.load(std::memory_order_acquire); }
  /// Sleeps until `deadline` or a stop request; returns false when stopped.
  bool SleepUntil(std::chrono::steady_clock::time_point deadline);
  bool SleepFor(double seconds);
  /// Waits up to `seconds` for a stop request; true if stopped.
  bool WaitForStop(double seconds);

 private:
  std::atomic<bool> stop_{false};
  std::mutex mutex_;
  std::condition_variable cv_;
};

}  // namespace femservo
