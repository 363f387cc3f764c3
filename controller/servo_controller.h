#pragma once
/// @file
/// One cycle of the deformation servo: checks that the inputs are fresh and
/// valid, picks the task's features out of the measurement and the model,
/// applies the control law, and advances the task. Pure: no LCM, no clock.

#include <string>
#include <utility>

#include "controller/broyden_jacobian.h"
#include "controller/control_law.h"
#include "controller/feasibility.h"
#include "controller/feature_hold.h"
#include "controller/servo_inputs.h"
#include "controller/task_sequencer.h"
#include "controller/workspace_guard.h"

namespace femservo::control {

/// How a task may run and when it fails (every task ends: done, or failed
/// with a TaskFailure). Each "after" is how long a condition must last.
struct ServoParams {
  ControlLawParams law;
  double max_feature_age = 0.15;   ///< s: older FEATURE_POINTS stop the motion
  double max_model_age = 0.15;     ///< s: older DEFORMATION_MODEL stops the motion
  bool require_tracked = false;    ///< stop when the model is flagged untracked
  bool refuse_infeasible = true;   ///< refuse a task the feasibility check rejects
  FeasibilityLimits feasibility;
  double broyden_rate = 0.1;
  double max_feature_loss = 1.0;     ///< s a task feature may be predicted by the model before the task fails
  double input_loss_after = 10.0;    ///< s without fresh features or a valid, fresh model before the task fails
                                     ///< (a link cut or a process restart shorter than this is waited out at rest)
  double max_feature_drift = 0.010;  ///< m the model may drift from a measured feature at rest (tracking degraded
                                     ///< beyond); moving, plus what the feature travels in max_feature_age
  double max_tracking_residual =
      0.010;                     ///< m, fem_server's cloud residual beyond which tracking is degraded (0: not checked)
  double degraded_after = 1.0;   ///< s of degraded tracking (net of half the good time) before the task fails;
                                 ///< while degraded, the twist is halved
  double max_step_time = 120.0;  ///< s per step when the task gives no timeout (0: none)
  double stall_after = 3.0;      ///< s an error outside the band may stay flat before the task fails (0: never)
  double stall_progress = 0.001;       ///< m the error must move by in stall_after
  bool require_model_at_start = true;  ///< refuse a task while no valid model is at hand
  WorkspaceLimits workspace;
  void Validate() const;
};

/// Result of one cycle.
struct ServoCommand {
  bool motion = false;                   ///< false: command an explicit stop
  Eigen::Matrix<double, 6, 1> V_G_C = Eigen::Matrix<double, 6, 1>::Zero();
  const char* reason = "";               ///< why no motion (static text; "" when moving)
  const ControlOutput* control = nullptr;  ///< the law's figures (when computed)
};

class ServoController {
 public:
  explicit ServoController(const ServoParams& params);

  /// Starts a task; refuses it (failed, with the reason) when a task feature
  /// is not measured (kNotSeen), when no valid model is at hand and
  /// require_model_at_start (kModelNotReady), or when the feasibility check
  /// rejects it (kInfeasible). Returns the check (feasible = false: refused).
  Feasibility StartTask(const TaskSpec& spec, const FeatureMeasurement& features, const ModelSnapshot& model,
                        double now);
  void StopTask(const std::string& reason);
  /// What StartTask would refuse the task for now, as (failure, why); kNone
  /// when its features are measured and (require_model_at_start) a valid
  /// model is at hand.
  std::pair<TaskFailure, std::string> Unready(const TaskSpec& spec, const FeatureMeasurement& features,
                                              const ModelSnapshot& model) const;

  /// The gripper's newest pose (for the workspace).
  void ObserveRobot(const RobotPose& robot) { robot_ = robot; }

  /// One control cycle at time `now` (s). `dt` is the measured period.
  const ServoCommand& Cycle(double now, double dt, const FeatureMeasurement& features, const ModelSnapshot& model);

  const TaskSequencer& task() const { return task_; }
  const ServoParams& params() const { return params_; }

 private:
  /// Fills input_ with the task's features: measured, or predicted by the
  /// model through a short loss (`now` >= 0; < 0 at the start: measured only).
  /// The problem when a feature cannot be had, "" otherwise.
  std::string Select(const FeatureMeasurement& features, const ModelSnapshot& model, double now);
  const ServoCommand& Stop(const char* reason);
  /// Fails the task and stops.
  const ServoCommand& Fail(TaskFailure failure, const std::string& detail);
  /// Whether a condition has lasted `after` s (`since` is its clock).
  static bool Lasted(bool condition, double now, double after, double* since);

  ServoParams params_;
  ControlLaw law_;
  BroydenJacobian broyden_;
  TaskSequencer task_;
  ControlInput input_;
  ServoCommand command_;
  Eigen::VectorXd previous_x_f_;
  Eigen::Matrix<double, 6, 1> previous_twist_ = Eigen::Matrix<double, 6, 1>::Zero();
  Eigen::Matrix<double, 6, 1> motion_since_features_ = Eigen::Matrix<double, 6, 1>::Zero();  // [m; rad]
  bool broyden_ready_ = false;
  int64_t last_feature_seq_ = -1;
  FeatureHold hold_;
  WorkspaceGuard workspace_;
  RobotPose robot_;
  std::string note_;      // the command's reason when it is not static text
  std::string degraded_;  // why tracking is degraded this cycle ("": it is not)
  double features_missing_since_ = -1.0, model_missing_since_ = -1.0, unselectable_since_ = -1.0;
  double degraded_time_ = 0.0;  // s, accumulated (decays at half rate when not degraded)
  int stall_step_ = -1;
  double stall_since_ = 0.0, stall_error_ = 0.0;
};

}  // namespace femservo::control
