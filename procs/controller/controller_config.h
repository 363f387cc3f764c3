#pragma once
/// @file
/// controller.yaml: the control law, input ages, and the loop. Every key is
/// optional; `femservo_controller --print-config` prints them all with their
/// defaults, docs and bounds.

#include <string>

#include "common/name_value.h"
#include "controller/feasibility.h"
#include "controller/servo_controller.h"
#include "procs/runtime/config_archive.h"

namespace femservo {

struct ControllerConfig {
  double rate = 60.0;
  std::string law = "dynamic";
  double lambda = 1.5;
  double lambda_far = 0.0;
  double lambda_slope = 0.0;
  double max_linear_speed = 0.10;
  double max_angular_speed = 0.50;
  double max_feature_age = 0.15;
  double max_model_age = 0.15;
  bool require_tracked = false;
  bool refuse_infeasible = true;
  double command_timeout = 0.1;
  bool realtime = true;
  /// Command key (command_authority.h): GRIPPER_CMDs are signed with it and
  /// only signed, fresh TASKs are taken. Must match the bridge's.
  std::string key_file;
  double task_max_age = 5.0;
  control::FeasibilityLimits feasibility;
  double max_feature_loss = 1.0;
  double input_loss_after = 10.0;
  double max_feature_drift = 0.010;
  double max_tracking_residual = 0.010;
  double degraded_after = 1.0;
  double max_step_time = 120.0;
  double stall_after = 3.0;
  bool require_model_at_start = true;
  double start_wait = 2.0;
  control::WorkspaceLimits workspace;

  template <class Archive>
  void Serialize(Archive* a) {
    a->Visit(FEMSERVO_NVP(rate).Doc("Hz, control loop").Range(1.0, 1000.0));
    a->Visit(
        FEMSERVO_NVP(law).Doc("eq. 26, eq. 11 (no gamma), model-free").OneOf({"dynamic", "quasi_static", "broyden"}));
    a->Visit(FEMSERVO_NVP(lambda).Doc("1/s, gain (the paper's 1.5)").Range(1e-3, 100.0));
    a->Visit(
        FEMSERVO_NVP(lambda_far).Doc("1/s, adaptive gain for large errors (0: constant lambda)").Range(0.0, lambda));
    a->Visit(FEMSERVO_NVP(lambda_slope).Doc("1/(s m), adaptive gain's slope at zero error").Range(0.0, 1e6));
    a->Visit(
        FEMSERVO_NVP(max_linear_speed).Doc("m/s, twist saturation (the Panda's Cartesian limit 1.7)").Range(1e-4, 1.7));
    a->Visit(FEMSERVO_NVP(max_angular_speed).Doc("rad/s").Range(1e-4, 2.5));
    a->Visit(FEMSERVO_NVP(max_feature_age).Doc("s: older FEATURE_POINTS, an explicit stop").Range(1e-3, 10.0));
    a->Visit(FEMSERVO_NVP(max_model_age).Doc("s: older DEFORMATION_MODEL, an explicit stop").Range(1e-3, 10.0));
    a->Visit(FEMSERVO_NVP(require_tracked).Doc("stop when fem_server reports the model untracked"));
    a->Visit(FEMSERVO_NVP(refuse_infeasible).Doc("refuse a task the feasibility check rejects"));
    a->Visit(FEMSERVO_NVP(command_timeout).Doc("s, validity of each GRIPPER_CMD at the bridge").Range(1e-3, 1.0));
    a->Visit(FEMSERVO_NVP(realtime).Doc("SCHED_FIFO when permitted"));
    a->Visit(FEMSERVO_NVP(key_file).Doc("command key; \"\": --key-file, $FEMSERVO_KEY_FILE, else the host key"));
    a->Visit(FEMSERVO_NVP(task_max_age).Doc("s a TASK's stamp may differ from this host's clock").Range(0.1, 60.0));
    a->Visit(FEMSERVO_NVP(feasibility).Doc("the check before a task starts"));
    a->Visit(FEMSERVO_NVP(max_feature_loss)
                 .Doc("s a task feature may be lost (the model predicts it) before the task fails")
                 .Range(0.0, 10.0));
    a->Visit(FEMSERVO_NVP(input_loss_after)
                 .Doc("s without fresh FEATURE_POINTS or a valid, fresh model before the task fails")
                 .Range(0.01, 60.0));
    a->Visit(FEMSERVO_NVP(max_feature_drift)
                 .Doc("m a feature's measurement may drift from the model's node (beyond: tracking degraded)")
                 .Range(1e-4, 1.0));
    a->Visit(FEMSERVO_NVP(max_tracking_residual)
                 .Doc("m, fem_server's cloud residual beyond which tracking is degraded (0: not checked)")
                 .Range(0.0, 1.0));
    a->Visit(FEMSERVO_NVP(degraded_after)
                 .Doc("s of degraded tracking (net of half the good time) before the task fails; degraded, the twist "
                      "is halved")
                 .Range(0.01, 60.0));
    a->Visit(FEMSERVO_NVP(max_step_time).Doc("s per step when a TASK gives no timeout (0: none)").Range(0.0, 3600.0));
    a->Visit(FEMSERVO_NVP(stall_after)
                 .Doc("s an error outside the band may stay flat (within 1 mm) before the task fails (0: never)")
                 .Range(0.0, 600.0));
    a->Visit(FEMSERVO_NVP(require_model_at_start).Doc("refuse a task while no valid, aligned model is at hand"));
    a->Visit(FEMSERVO_NVP(start_wait)
                 .Doc("s a TASK waits for its features and a valid model before it is refused")
                 .Range(0.0, 60.0));
    a->Visit(FEMSERVO_NVP(workspace).Doc("the gripper's box: robot_bridge's workspace, never pushed through"));
  }
  /// The core's parameters.
  control::ServoParams ToServoParams() const;
};

}  // namespace femservo
