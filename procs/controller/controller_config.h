#pragma once
/// @file
/// controller.yaml: the control law, input ages, and the loop.

#include <string>

#include "controller/servo_controller.h"
#include "procs/runtime/config.h"

namespace femservo {

struct ControllerConfig {
  double rate = 60.0;             ///< Hz, control loop
  std::string law = "dynamic";    ///< dynamic (eq. 26), quasi_static (eq. 11), broyden (model-free)
  double lambda = 1.5;            ///< 1/s, gain (the paper's value)
  double lambda_far = 0.0;        ///< 1/s, adaptive gain for large errors (0: constant lambda)
  double lambda_slope = 0.0;      ///< 1/(s m), adaptive gain slope at zero error
  double max_linear_speed = 0.10;   ///< m/s
  double max_angular_speed = 0.50;  ///< rad/s
  double max_feature_age = 0.15;  ///< s
  double max_model_age = 0.15;    ///< s
  bool require_tracked = false;   ///< stop when fem_server reports the model untracked
  bool refuse_infeasible = true;
  double command_timeout = 0.1;   ///< s, validity of each GRIPPER_CMD at the bridge
  bool realtime = true;           ///< SCHED_FIFO when permitted
  /// Command key (command_authority.h): GRIPPER_CMDs are signed with it and
  /// only signed, fresh TASKs are taken. "" = --key-file, $FEMSERVO_KEY_FILE
  /// or the host key. Must match the bridge's.
  std::string key_file;
  double task_max_age = 5.0;      ///< s a TASK's stamp may differ from this host's clock
  control::FeasibilityLimits feasibility;

  void Read(ConfigNode& n);
  void Validate() const;
  /// The core's parameters.
  control::ServoParams ToServoParams() const;
};

}  // namespace femservo
