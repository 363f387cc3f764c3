#pragma once
/// @file
/// What robot_bridge tells people, once per change (the 1 kHz tick cannot
/// log): each fault latch logged with its reason and the figures behind it,
/// each command-timeout hold (rate limited) and its end, and HEARTBEAT's
/// detail kept to "FAULT: <reason>" or "holding: ..." while they last.
/// Runs on the ROBOT_STATE publisher thread.

#include <mutex>
#include <string>

#include "procs/runtime/logging.h"
#include "procs/runtime/process_health.h"
#include "robot_bridge/bridge_core.h"

namespace femservo {

class BridgeReporter {
 public:
  explicit BridgeReporter(ProcessHealth& health) : health_(health) {}

  /// What HEARTBEAT detail says when nothing is wrong (e.g. "not real-time:
  /// ...", "UNAUTHENTICATED"); thread-safe.
  void SetBaseDetail(const std::string& detail);

  /// One published state: logs and sets the detail when the mode or the
  /// reason changed since the last call.
  void Observe(const bridge::BridgeOutput& out);

  /// The text of `out`'s situation for HEARTBEAT detail ("" when all is well).
  static std::string Situation(const bridge::BridgeOutput& out);

 private:
  void UpdateDetail(const std::string& situation);

  ProcessHealth& health_;
  std::mutex mutex_;
  std::string base_;
  std::string situation_;
  bridge::Mode mode_{bridge::Mode::kIdle};
  bridge::StopReason reason_{bridge::StopReason::kNone};
  bool first_ = true;
  log::RateLimiter hold_log_{1.0};
};

}  // namespace femservo
