#include "procs/controller/controller_config.h"

namespace femservo {

control::ServoParams ControllerConfig::ToServoParams() const {
  control::ServoParams p;
  p.law.law = control::LawFromName(law);
  p.law.gain.lambda_0 = lambda;
  p.law.gain.lambda_inf = lambda_far > 0.0 ? lambda_far : lambda;
  p.law.gain.slope_0 = lambda_far > 0.0 ? lambda_slope : 0.0;
  p.law.max_linear_speed = max_linear_speed;
  p.law.max_angular_speed = max_angular_speed;
  p.max_feature_age = max_feature_age;
  p.max_model_age = max_model_age;
  p.require_tracked = require_tracked;
  p.refuse_infeasible = refuse_infeasible;
  p.feasibility = feasibility;
  p.max_feature_loss = max_feature_loss;
  p.input_loss_after = input_loss_after;
  p.max_feature_drift = max_feature_drift;
  p.max_tracking_residual = max_tracking_residual;
  p.degraded_after = degraded_after;
  p.max_step_time = max_step_time;
  p.stall_after = stall_after;
  p.require_model_at_start = require_model_at_start;
  p.workspace = workspace;
  return p;
}

}  // namespace femservo
