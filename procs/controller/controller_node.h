#pragma once
/// @file
/// The controller process's LCM edge: subscriptions into latest-value slots,
/// one cycle of the servo per tick, GRIPPER_CMD and CONTROL_STATUS out.

#include <mutex>
#include <optional>

#include "controller/servo_controller.h"
#include "femservo/control_status_t.hpp"
#include "femservo/gripper_cmd_t.hpp"
#include "femservo/task_t.hpp"
#include "procs/controller/controller_config.h"
#include "procs/runtime/command_authority.h"
#include "procs/runtime/fixed_rate_loop.h"
#include "procs/runtime/freshness_guard.h"
#include "procs/runtime/process_main.h"

namespace femservo {

class ControllerNode {
 public:
  /// With a key, every GRIPPER_CMD carries its mac (message_auth.h) and a
  /// TASK START is taken only signed and fresh (STOP and PAUSE stay open).
  ControllerNode(const ControllerConfig& config, ProcessContext& ctx, const CommandAuthority& authority);
  /// Subscribes (call before the loop starts).
  void Subscribe();
  /// The loop's statistics, whose overruns CONTROL_STATUS reports (may be null).
  void set_loop_stats(const LoopStats* stats) { loop_stats_ = stats; }
  /// One control cycle at `now` (s, the process clock), `dt` the measured period.
  void Tick(double now, double dt);

 private:
  /// Why a TASK is refused (unsigned, forged, replayed), or nullopt. Receive thread.
  std::optional<std::string> TaskRefusal(const task_t& task);
  void HandleTask(const task_t& task, double now);
  /// Starts the pending TASK once its features and model are there, or refuses it after start_wait.
  void TryStartPending(double now);
  /// Ends the task when the bridge no longer runs the session it began in
  /// (a fault, a disarm, a restart): no later ARM may resume it.
  void EndTaskOnBridgeChange();
  void Publish(double now, const control::ServoCommand& cmd);

  ControllerConfig config_;
  ProcessContext& ctx_;
  std::optional<CommandKey> key_;
  const LoopStats* loop_stats_ = nullptr;
  control::ServoController servo_;

  std::mutex mutex_;  // guards the *_in_ slots written by the receive thread
  control::FeatureMeasurement features_in_;
  control::ModelSnapshot model_in_;
  std::optional<task_t> task_in_;
  int64_t session_in_ = 0;
  int8_t robot_mode_in_ = -1;     // robot_state_t.MODE_*, -1: no ROBOT_STATE yet
  control::RobotPose robot_in_;   // the gripper, for the workspace
  std::optional<task_t> pending_start_;  // a TASK waiting for its features and model (start_wait)
  double pending_until_ = 0.0;
  std::string robot_fault_in_;    // set while the bridge is in fault
  FreshnessGuard task_freshness_; // receive thread
  log::RateLimiter task_refusal_log_{1.0};

  control::FeatureMeasurement features_;  // the loop's copies
  control::ModelSnapshot model_;
  int64_t session_ = 0;
  int8_t robot_mode_ = -1;
  std::string robot_fault_;
  int64_t task_session_ = 0;      // the bridge session the task runs in (0: not armed when it began)
  int64_t task_id_ = -1;
  double predicted_residual_ = -1.0;
  std::string stop_reason_;
  gripper_cmd_t cmd_{};
  control_status_t status_{};
};

}  // namespace femservo
