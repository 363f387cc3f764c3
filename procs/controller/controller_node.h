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
#include "procs/runtime/command_key.h"
#include "procs/runtime/fixed_rate_loop.h"
#include "procs/runtime/process_main.h"

namespace femservo {

class ControllerNode {
 public:
  /// With a key, every GRIPPER_CMD carries its mac (gripper_cmd_auth.h).
  ControllerNode(const ControllerConfig& config, ProcessContext& ctx, std::optional<CommandKey> key);
  /// Subscribes (call before the loop starts).
  void Subscribe();
  /// The loop's statistics, whose overruns CONTROL_STATUS reports (may be null).
  void set_loop_stats(const LoopStats* stats) { loop_stats_ = stats; }
  /// One control cycle at `now` (s, the process clock), `dt` the measured period.
  void Tick(double now, double dt);

 private:
  void HandleTask(const task_t& task, double now);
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

  control::FeatureMeasurement features_;  // the loop's copies
  control::ModelSnapshot model_;
  int64_t session_ = 0;
  int64_t task_id_ = -1;
  double predicted_residual_ = -1.0;
  std::string stop_reason_;
  gripper_cmd_t cmd_{};
  control_status_t status_{};
};

}  // namespace femservo
