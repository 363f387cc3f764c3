#pragma once
/// @file
/// The one logging wrapper of femservo processes (spdlog underneath), and a
/// rate limiter for messages from inside loops.

#include <atomic>
#include <cstdint>
#include <string>

#include <spdlog/spdlog.h>

namespace femservo::log {

/// Sets up the process logger: "[time] [name] [level] message" on stderr.
/// `level` is one of trace, debug, info, warn, error, off.
void Init(const std::string& process_name, const std::string& level = "info");

/// Lets at most one message through per `interval` seconds; counts the rest,
/// so the next message that passes can say how many were suppressed.
class RateLimiter {
 public:
  explicit RateLimiter(double interval = 1.0) : interval_(interval) {}
  /// True when a message may be logged now; *suppressed gets the number of
  /// messages suppressed since the last one let through.
  bool Allow(int64_t* suppressed = nullptr);

 private:
  double interval_;
  std::atomic<double> last_{-1e300};
  std::atomic<int64_t> suppressed_{0};
};

}  // namespace femservo::log
