#pragma once
/// @file
/// sim_world: the true object of the simulation. A FEM of the object (its own
/// mesh and material) in the robot base frame B, its gripper-held nodes moved
/// by ROBOT_STATE's X_BG, gravity along -z_B; SIM_OBJECT_TRUTH in the camera
/// frame C (X_CB from ROBOT_STATE: X_CG X_BG^-1) at the camera rate.

#include <memory>
#include <mutex>
#include <optional>

#include "femservo/robot_state_t.hpp"
#include "femservo/sim_push_t.hpp"
#include "procs/runtime/logging.h"
#include "procs/runtime/process_main.h"
#include "procs/sim_world/keep_up_monitor.h"
#include "procs/sim_world/sim_object.h"
#include "procs/sim_world/sim_world_config.h"

namespace femservo {

class SimWorldNode {
 public:
  SimWorldNode(const SimWorldConfig& config, ProcessContext& ctx);
  void Subscribe();
  /// One physics step at `now` (s, the process's clock); publishes the truth
  /// when due. `overruns`: the loop's missed periods since start, for the
  /// keep-up check.
  void Tick(double now, double dt, int64_t overruns);

 private:
  void PublishTruth(const Eigen::Isometry3d& X_CB);
  ValidationResult CheckPush(const sim_push_t& m) const;
  /// Applies (or ends) the disturbance push at `now`.
  void ApplyPush(double now, const Eigen::Isometry3d& X_BC);
  /// Closes a keep-up window when due: HEARTBEAT detail, rate-limited warning.
  void CheckKeepUp(double now, int64_t overruns);
  /// What the robot input and the push say of this tick.
  enum class Input { kWaitingForRobot, kFresh, kStale, kPushed };
  /// State and detail from the input and keeping up; set only when one of
  /// them changed (the detail is a string). While waiting for ROBOT_STATE
  /// the state is left as it is.
  void UpdateHealth(Input input);

  SimWorldConfig config_;
  ProcessContext& ctx_;
  SimObject object_;

  std::mutex mutex_;
  Eigen::Isometry3d X_BG_in_ = Eigen::Isometry3d::Identity();
  Eigen::Isometry3d X_CG_in_ = Eigen::Isometry3d::Identity();
  double robot_received_ = -1.0;
  std::optional<sim_push_t> push_in_;  // a new SIM_PUSH, guarded by mutex_

  sim_push_t push_{};       // the running push
  double push_end_ = -1.0;  // s, when it ends (< 0: none)

  KeepUpMonitor keep_up_;
  std::string keep_up_detail_;   // the last window's verdict ("" on the wall clock when keeping up)
  bool keeps_up_ = true;
  bool health_dirty_ = true;
  Input input_ = Input::kWaitingForRobot;
  log::RateLimiter keep_up_log_{10.0};
  bool started_ = false;

  double next_truth_ = 0.0;
  int64_t steps_ = 0;
  int64_t truth_seq_ = 0;
};

}  // namespace femservo
