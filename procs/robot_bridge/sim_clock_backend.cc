#include "procs/robot_bridge/sim_clock_backend.h"

#include <cmath>

namespace femservo {

SimClockBackend::SimClockBackend(const bridge::SimConfig& config, SimClock& clock, StopToken& stop,
                                 double stall_timeout)
    : config_(config), panda_(config), clock_(clock), stop_(stop), stall_timeout_(stall_timeout) {}

bool SimClockBackend::WaitUntil(int64_t utime) {
  while (clock_.NowUtime() < utime) {
    if (!stop_.stop_requested()) {
      clock_.SleepUntil(utime, stop_);  // returns early on a stop request
    } else if (!clock_.WaitFor(utime, stall_timeout_)) {
      return false;
    }
  }
  return true;
}

bool SimClockBackend::Run(bridge::CycleHandler* handler) {
  const int64_t period_us = std::max<int64_t>(1, std::llround(config_.period * 1e6));
  // Before the first SIM_CLOCK nothing has moved: a stop then is a clean finish.
  if (!clock_.WaitUntilStarted(stop_)) return true;
  int64_t deadline = clock_.NowUtime();
  int64_t previous = -1;
  while (true) {
    if (!WaitUntil(deadline)) return true;  // time stopped after a stop request: nothing moves any more
    const int64_t now = clock_.NowUtime();
    const double period = previous < 0 ? 0.0 : 1e-6 * static_cast<double>(now - previous);
    previous = now;
    const bridge::CycleCommand cmd = handler->OnCycle(panda_.state(), period);
    if (!panda_.Step(period > 0.0 ? period : config_.period, cmd.dq)) return false;
    if (cmd.finished) return true;
    // The next period after this cycle; late ones are not caught up in a burst.
    deadline = std::max(deadline, now) + period_us;
  }
}

bool SimClockBackend::Recover() {
  panda_.ClearReflex();
  return true;
}

}  // namespace femservo
