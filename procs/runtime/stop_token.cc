#include "procs/runtime/stop_token.h"

namespace femservo {

void StopToken::RequestStop() {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    stop_.store(true, std::memory_order_release);
  }
  cv_.notify_all();
}

bool StopToken::SleepUntil(std::chrono::steady_clock::time_point deadline) {
  std::unique_lock<std::mutex> lock(mutex_);
  cv_.wait_until(lock, deadline, [this] { return stop_.load(std::memory_order_acquire); });
  return !stop_.load(std::memory_order_acquire);
}

bool StopToken::SleepFor(double seconds) {
  return SleepUntil(std::chrono::steady_clock::now() +
                    std::chrono::duration_cast<std::chrono::steady_clock::duration>(
                        std::chrono::duration<double>(seconds)));
}

bool StopToken::WaitForStop(double seconds) { return !SleepFor(seconds); }

}  // namespace femservo
