#include "procs/runtime/clock.h"

#include <time.h>

namespace femservo {

int64_t WallUtime() {
  timespec ts;
  clock_gettime(CLOCK_REALTIME, &ts);
  return static_cast<int64_t>(ts.tv_sec) * 1000000 + ts.tv_nsec / 1000;
}

double MonotonicSeconds() {
  timespec ts;
  clock_gettime(CLOCK_MONOTONIC, &ts);
  return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}

double ThreadCpuSeconds() {
  timespec ts;
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}

int64_t WallClock::NowUtime() const { return WallUtime(); }

bool WallClock::SleepUntil(int64_t utime, StopToken& stop) {
  const int64_t wait_us = utime - WallUtime();
  if (wait_us <= 0) return !stop.stop_requested();
  return stop.SleepUntil(std::chrono::steady_clock::now() + std::chrono::microseconds(wait_us));
}

int64_t SimClock::NowUtime() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return now_;
}

bool SimClock::started() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return started_;
}

void SimClock::Set(int64_t utime) {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    const bool first = !started_;
    started_ = true;
    if (utime <= now_ && !first) return;
    now_ = utime;
    sleeping_ = false;
  }
  cv_.notify_all();
}

bool SimClock::WaitUntilStarted(StopToken& stop) {
  std::unique_lock<std::mutex> lock(mutex_);
  while (!started_) {
    if (stop.stop_requested()) return false;
    sleeping_ = true;
    sleeping_cv_.notify_all();
    cv_.wait_for(lock, std::chrono::milliseconds(10));
  }
  return !stop.stop_requested();
}

bool SimClock::WaitUntilSleeping(double timeout) {
  std::unique_lock<std::mutex> lock(mutex_);
  return sleeping_cv_.wait_for(lock, std::chrono::duration<double>(timeout), [this] { return sleeping_; });
}

bool SimClock::WaitFor(int64_t utime, double timeout) {
  std::unique_lock<std::mutex> lock(mutex_);
  return cv_.wait_for(lock, std::chrono::duration<double>(timeout), [&] { return now_ >= utime; });
}

double SimClock::time_factor() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return time_factor_;
}

void SimClock::set_time_factor(double time_factor) {
  std::lock_guard<std::mutex> lock(mutex_);
  time_factor_ = time_factor;
}

bool SimClock::SleepUntil(int64_t utime, StopToken& stop) {
  std::unique_lock<std::mutex> lock(mutex_);
  // Wake in slices so a stop request (signalled on the token, not on cv_) is seen quickly.
  while (now_ < utime) {
    if (stop.stop_requested()) return false;
    sleeping_ = true;
    sleeping_cv_.notify_all();
    cv_.wait_for(lock, std::chrono::milliseconds(10));
  }
  return !stop.stop_requested();
}

}  // namespace femservo
