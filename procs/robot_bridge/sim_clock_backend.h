#pragma once
/// @file
/// The simulated Panda on simulated time (robot_bridge --sim-clock): the same
/// SimPanda as SimBackend, ticked when SIM_CLOCK reaches each period instead
/// of on CLOCK_MONOTONIC, so the robot moves at the system's time factor.
///
/// A late wake-up (several SIM_CLOCK ticks passed) runs one cycle over the
/// measured simulated period: SimPanda integrates any dt exactly, the bridge
/// core's limiter and watchdog use the same times, and the handler counts the
/// missed periods as overruns — as SimBackend does for a late wall wake-up.

#include <atomic>

#include "procs/runtime/clock.h"
#include "procs/runtime/stop_token.h"
#include "robot_bridge/sim_backend.h"

namespace femservo {

class SimClockBackend final : public bridge::RobotBackend {
 public:
  /// `clock` drives the loop; after `stop` is requested the loop still runs
  /// (the handler brings the robot to rest) while simulated time goes on, and
  /// ends when it stands still for `stall_timeout` wall seconds. Both outlive
  /// the backend.
  SimClockBackend(const bridge::SimConfig& config, SimClock& clock, StopToken& stop, double stall_timeout = 1.0);
  bool Run(bridge::CycleHandler* handler) override;
  bridge::JointMeasurement ReadOnce() override { return panda_.state(); }
  bool Recover() override;
  const char* last_error() const override { return panda_.reflex_text(); }

 private:
  /// Waits until the clock reaches `utime`; false when time stood still
  /// after a stop request.
  bool WaitUntil(int64_t utime);

  bridge::SimConfig config_;
  bridge::SimPanda panda_;
  SimClock& clock_;
  StopToken& stop_;
  double stall_timeout_;
};

}  // namespace femservo
