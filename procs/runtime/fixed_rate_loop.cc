#include "procs/runtime/fixed_rate_loop.h"

#include <cmath>
#include <stdexcept>
#include <string>

namespace femservo {

LoopStats::Window LoopStats::TakeWindow() {
  Window w;
  w.ticks = window_ticks.exchange(0);
  w.worst_body = worst_body.exchange(0.0);
  return w;
}

FixedRateLoop::FixedRateLoop(Clock& clock, double period, StopToken& stop)
    : clock_(clock), period_(period), stop_(stop) {
  if (!(period > 0.0) || !std::isfinite(period)) {
    throw std::invalid_argument("FixedRateLoop: period must be > 0 s, got " + std::to_string(period));
  }
}

void FixedRateLoop::Run(const std::function<void(int64_t now_utime, double dt)>& body) {
  const int64_t period_us = std::max<int64_t>(1, std::llround(period_ * 1e6));
  if (!clock_.WaitUntilStarted(stop_)) return;
  int64_t deadline = clock_.NowUtime();
  int64_t previous = -1;
  while (!stop_.stop_requested()) {
    if (!clock_.SleepUntil(deadline, stop_)) break;
    const int64_t now = clock_.NowUtime();
    const double dt = previous < 0 ? period_ : 1e-6 * static_cast<double>(now - previous);
    previous = now;

    const double t0 = MonotonicSeconds();
    body(now, dt);
    const double body_time = MonotonicSeconds() - t0;

    stats_.ticks.fetch_add(1);
    stats_.window_ticks.fetch_add(1);
    double worst = stats_.worst_body.load();
    while (body_time > worst && !stats_.worst_body.compare_exchange_weak(worst, body_time)) {
    }

    deadline += period_us;
    const int64_t after = clock_.NowUtime();
    if (after >= deadline + period_us) {
      // Late by a whole period or more: skip the missed deadlines (counted as
      // overruns) to the next one in the future, keeping the phase. No burst.
      const int64_t missed = (after - deadline) / period_us + 1;
      stats_.overruns.fetch_add(missed);
      deadline += missed * period_us;
    }
  }
}

}  // namespace femservo
