#pragma once
/// @file
/// Checks every ROBOT_STATE a test sees against the limits the bridge was
/// configured with (its robot_bridge.yaml: margins of the Panda datasheet,
/// workspace box), so a test can show the robot never went beyond them.

#include <mutex>
#include <string>
#include <vector>

#include "femservo/robot_state_t.hpp"
#include "robot_bridge/panda_limits.h"
#include "robot_bridge/twist_limits.h"

namespace femservo::testing {

/// What is checked, per ROBOT_STATE (B frame, SI units):
/// - |dq_cmd_i| <= dq_max_i and |dq_i| <= 1.05 dq_max_i (the measurement may overshoot a little),
/// - the mean commanded acceleration between two states >= 10 ms apart,
///   |d dq_cmd_i| <= ddq_max_i (dt + stale), where `stale` (the largest
///   bridge tick period reported in between, plus 1 ms) covers a snapshot
///   published one tick late,
/// - q inside the joint range, p_BG inside the workspace box (+ its tolerance),
/// - |v_G| <= 1.05 v_max, |w_G| <= 1.05 w_max.
/// Thread-safe: Check() may run on a receive thread.
class LimitWatch {
 public:
  /// Reads the limits from a robot_bridge.yaml (throws ConfigError naming the key).
  explicit LimitWatch(const std::string& bridge_config_path);
  void Check(const robot_state_t& s);
  int64_t checked();
  /// The first violations (at most 20), each naming the quantity, joint, value and limit.
  std::vector<std::string> violations();
  /// Largest ratio of |dq_cmd| to its limit, and of a velocity change to the
  /// change allowed (the acceleration limit times dt + stale), over all joints and states.
  double peak_velocity_ratio();
  double peak_acceleration_ratio();
  const bridge::JointLimits& joint_limits() const { return limits_; }

 private:
  void Violation(const std::string& what);

  bridge::JointLimits limits_;
  bridge::WorkspaceBox workspace_;
  std::mutex mutex_;
  int64_t checked_ = 0;
  int64_t current_seq_ = 0;
  int64_t violation_count_ = 0;
  std::vector<std::string> violations_;
  bool have_ref_ = false;
  robot_state_t ref_{};
  double stale_since_ref_ = 0.0;
  double peak_v_ = 0.0, peak_a_ = 0.0;
};

}  // namespace femservo::testing
