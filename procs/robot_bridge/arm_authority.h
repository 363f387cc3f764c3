#pragma once
/// @file
/// Who may arm the robot: the check of a BRIDGE_CMD ARM (docs/SECURITY.md).
///
/// An ARM hands the robot to a controller, so with a command key it must
///  - carry a valid mac under the key (message_auth.h),
///  - answer the bridge's current challenge: `nonce` equal to the
///    `arm_nonce` the bridge publishes in ROBOT_STATE, drawn at random at
///    start and again after every accepted ARM — so an ARM is good once, and
///    an ARM recorded in a log, or sent to an earlier instance of the
///    bridge, is refused,
///  - be fresh: `header.utime` within `max_age` of the bridge's wall clock,
///    and newer than the last accepted ARM.
/// Without a key (an explicit `unauthenticated` deployment) every ARM is taken.
/// DISARM and STOP are never checked here: anyone may stop the robot.
///
/// Thread-safe: Check runs on the receive thread, nonce() on the publisher's.

#include <atomic>
#include <cstdint>
#include <mutex>
#include <optional>
#include <string>

#include "femservo/bridge_cmd_t.hpp"
#include "procs/runtime/command_key.h"
#include "procs/runtime/freshness_guard.h"

namespace femservo {

class ArmAuthority {
 public:
  /// `max_age`: s an ARM's utime may differ from the bridge's wall clock.
  ArmAuthority(std::optional<CommandKey> key, double max_age = 5.0);

  /// The challenge the next ARM must carry (> 0).
  int64_t nonce() const { return nonce_.load(); }

  /// nullopt when the ARM is taken (the challenge is then renewed);
  /// otherwise why it is refused, in words for the log and ROBOT_STATE.
  std::optional<std::string> Check(const bridge_cmd_t& arm, int64_t now_utime);

  int64_t refused() const { return refused_.load(); }
  bool authenticated() const { return key_.has_value(); }

 private:
  std::optional<std::string> Why(const bridge_cmd_t& arm, int64_t now_utime) const;

  std::optional<CommandKey> key_;
  std::mutex mutex_;
  std::atomic<int64_t> nonce_{0};
  FreshnessGuard freshness_;
  std::atomic<int64_t> refused_{0};
};

/// A fresh random challenge (> 0), from the system's CSPRNG.
int64_t NewArmNonce();

}  // namespace femservo
