#pragma once
/// @file
/// Watches every ROBOT_STATE: checks each one against the limits the bridge
/// enforces (config/robot_bridge.yaml's margins on the Panda datasheet and its
/// workspace box) and keeps a compact timeline for rest and mode checks.

#include <condition_variable>
#include <functional>
#include <mutex>
#include <optional>
#include <string>
#include <vector>

#include "femservo/robot_state_t.hpp"
#include "procs/runtime/lcm_node.h"
#include "robot_bridge/bridge_core.h"

namespace femservo::testing {

/// One ROBOT_STATE, reduced.
struct RobotSample {
  double recv = 0.0;         // monotonic s, at receipt in the test
  int64_t seq = 0;
  double joint_speed = 0.0;  // rad/s, max |dq_i| (measured)
  double linear_speed = 0.0; // m/s, |v| of G (measured)
  int8_t mode = 0;           // robot_state_t::MODE_*
  int64_t session = 0;
  int64_t last_cmd_seq = -1;
  int64_t command_holds = 0; // the bridge's command-timeout holds since it started
};

/// What the limit checks saw over every ROBOT_STATE so far.
struct LimitFigures {
  int64_t states = 0;
  int64_t breaches = 0;
  std::string first_breach;       // "" when none
  double max_dq_ratio = 0.0;      // max_i |dq_i| / dq_max_i
  double max_ddq_ratio = 0.0;     // max_i (lower bound of |mean ddq_i| over >= 100 ms) / ddq_max_i
  double max_v = 0.0, v_max = 0.0;  // m/s, linear speed of G and its limit
  double max_w = 0.0, w_max = 0.0;  // rad/s
  double min_workspace_margin = 1e9;  // m, distance of G inside the box (< 0: outside)
  double min_joint_margin = 1e9;      // rad, distance of q inside [q_lo, q_hi]
  int64_t late_ticks = 0;         // newest ROBOT_STATE's count (since the bridge started)
  double max_period = 0.0;        // s, worst tick period reported
};

class RobotWatch {
 public:
  /// Subscribes (before `node` starts). Limits: JointLimits::FromMargins of
  /// the config's margins and its workspace box.
  RobotWatch(LcmNode& node, const bridge::BridgeConfig& config);

  std::optional<RobotSample> Latest();
  /// Samples received at or after `since` (monotonic s).
  std::vector<RobotSample> Since(double since);
  /// Waits up to `timeout` s for a sample satisfying `pred`, received at or
  /// after `since`; returns it.
  std::optional<RobotSample> WaitFor(const std::function<bool(const RobotSample&)>& pred, double since,
                                     double timeout);
  LimitFigures figures();
  /// `fault` of the newest ROBOT_STATE.
  std::string fault();

 private:
  void Check(const robot_state_t& m, double recv);
  void Breach(const std::string& what);

  bridge::JointLimits limits_;
  bridge::WorkspaceBox workspace_;
  std::mutex mutex_;
  std::condition_variable cv_;
  std::vector<RobotSample> samples_;
  LimitFigures figures_;
  std::string fault_;
  bool have_ref_ = false;        // acceleration reference sample
  int64_t ref_utime_ = 0;
  double ref_dq_[7] = {};
};

}  // namespace femservo::testing
