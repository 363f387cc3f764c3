#pragma once
/// @file
/// One cycle of the deformation servo: checks that the inputs are fresh and
/// valid, picks the task's features out of the measurement and the model,
/// applies the control law, and advances the task. Pure: no LCM, no clock.

#include <string>

#include "controller/broyden_jacobian.h"
#include "controller/control_law.h"
#include "controller/feasibility.h"
#include "controller/servo_inputs.h"
#include "controller/task_sequencer.h"

namespace femservo::control {

struct ServoParams {
  ControlLawParams law;
  double max_feature_age = 0.15;   ///< s: older FEATURE_POINTS stop the motion
  double max_model_age = 0.15;     ///< s: older DEFORMATION_MODEL stops the motion
  bool require_tracked = false;    ///< stop when the model is flagged untracked
  bool refuse_infeasible = true;   ///< refuse a task the feasibility check rejects
  FeasibilityLimits feasibility;
  double broyden_rate = 0.1;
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

  /// Starts a task; runs the feasibility check on `model` if it has the
  /// task's features. Returns the check (feasible = false: refused, not started).
  Feasibility StartTask(const TaskSpec& spec, const FeatureMeasurement& features, const ModelSnapshot& model,
                        double now);
  void StopTask(const std::string& reason);

  /// One control cycle at time `now` (s). `dt` is the measured period.
  const ServoCommand& Cycle(double now, double dt, const FeatureMeasurement& features, const ModelSnapshot& model);

  const TaskSequencer& task() const { return task_; }
  const ServoParams& params() const { return params_; }

 private:
  bool Select(const FeatureMeasurement& features, const ModelSnapshot& model);
  const ServoCommand& Stop(const char* reason);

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
};

}  // namespace femservo::control
