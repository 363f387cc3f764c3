#include "procs/controller/controller_config.h"

namespace femservo {

void ControllerConfig::Read(ConfigNode& n) {
  n.Get("rate", &rate);
  n.Get("law", &law);
  n.Get("lambda", &lambda);
  n.Get("lambda_far", &lambda_far);
  n.Get("lambda_slope", &lambda_slope);
  n.Get("max_linear_speed", &max_linear_speed);
  n.Get("max_angular_speed", &max_angular_speed);
  n.Get("max_feature_age", &max_feature_age);
  n.Get("max_model_age", &max_model_age);
  n.Get("require_tracked", &require_tracked);
  n.Get("refuse_infeasible", &refuse_infeasible);
  n.Get("command_timeout", &command_timeout);
  n.Get("realtime", &realtime);
  n.Get("key_file", &key_file);
  n.Get("task_max_age", &task_max_age);
  ConfigNode f = n.Child("feasibility");
  f.Get("max_translation", &feasibility.max_translation);
  f.Get("max_rotation", &feasibility.max_rotation);
  f.Get("warn_residual", &feasibility.warn_residual);
  f.Get("refuse_residual", &feasibility.refuse_residual);
}

void ControllerConfig::Validate() const {
  CheckRange("rate", rate, 1.0, 1000.0);
  CheckOneOf("law", law, {"dynamic", "quasi_static", "broyden"});
  CheckRange("lambda", lambda, 1e-3, 100.0);
  CheckConfig(lambda_far == 0.0 || (lambda_far > 0.0 && lambda_far <= lambda), "lambda_far",
              "must be 0 (constant gain) or in (0, lambda]");
  CheckRange("lambda_slope", lambda_slope, 0.0, 1e6);
  CheckRange("max_linear_speed", max_linear_speed, 1e-4, 1.7);  // the Panda's Cartesian limit
  CheckRange("max_angular_speed", max_angular_speed, 1e-4, 2.5);
  CheckRange("max_feature_age", max_feature_age, 1e-3, 10.0);
  CheckRange("max_model_age", max_model_age, 1e-3, 10.0);
  CheckRange("command_timeout", command_timeout, 1e-3, 1.0);
  CheckRange("task_max_age", task_max_age, 0.1, 60.0);
  CheckRange("feasibility.max_translation", feasibility.max_translation, 1e-3, 2.0);
  CheckRange("feasibility.max_rotation", feasibility.max_rotation, 1e-3, 6.3);
  CheckRange("feasibility.warn_residual", feasibility.warn_residual, 0.0, 1.0);
  CheckRange("feasibility.refuse_residual", feasibility.refuse_residual, feasibility.warn_residual, 1.0);
}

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
  return p;
}

}  // namespace femservo
