#include "procs/runtime/logging.h"

#include <spdlog/sinks/stdout_color_sinks.h>

#include "procs/runtime/clock.h"

namespace femservo::log {

void Init(const std::string& process_name, const std::string& level) {
  auto logger = spdlog::stderr_color_mt(process_name);
  logger->set_pattern("[%H:%M:%S.%e] [%n] [%^%l%$] %v");
  logger->set_level(spdlog::level::from_str(level));
  spdlog::set_default_logger(logger);
  spdlog::flush_on(spdlog::level::warn);
}

bool RateLimiter::Allow(int64_t* suppressed) {
  const double now = MonotonicSeconds();
  double last = last_.load();
  if (now - last >= interval_ && last_.compare_exchange_strong(last, now)) {
    const int64_t s = suppressed_.exchange(0);
    if (suppressed) *suppressed = s;
    return true;
  }
  suppressed_.fetch_add(1);
  return false;
}

}  // namespace femservo::log
