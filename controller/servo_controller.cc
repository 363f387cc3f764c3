#include "controller/servo_controller.h"

#include <stdexcept>

namespace femservo::control {

void ServoParams::Validate() const {
  law.Validate();
  if (!(max_feature_age > 0.0) || !(max_model_age > 0.0)) {
    throw std::invalid_argument("servo: max_feature_age and max_model_age must be > 0 s");
  }
  if (!(broyden_rate > 0.0 && broyden_rate <= 1.0)) throw std::invalid_argument("servo: broyden_rate must be in (0, 1]");
}

ServoController::ServoController(const ServoParams& params)
    : params_(params), law_(params.law), broyden_(params.broyden_rate) {
  params_.Validate();
}

namespace {
int IndexOf(const std::vector<int>& ids, int id) {
  for (size_t i = 0; i < ids.size(); ++i) {
    if (ids[i] == id) return static_cast<int>(i);
  }
  return -1;
}
}  // namespace

bool ServoController::Select(const FeatureMeasurement& features, const ModelSnapshot& model) {
  const std::vector<int>& want = task_.spec().feature_ids;
  const Eigen::Index n = static_cast<Eigen::Index>(3 * want.size());
  input_.x_f.resize(n);
  input_.J.resize(n, 6);
  input_.gamma.resize(n);
  for (size_t k = 0; k < want.size(); ++k) {
    const int fi = IndexOf(features.ids, want[k]);
    const int mi = IndexOf(model.ids, want[k]);
    if (fi < 0 || !features.valid[static_cast<size_t>(fi)] || mi < 0) return false;
    const Eigen::Index r = static_cast<Eigen::Index>(3 * k);
    input_.x_f.segment<3>(r) = features.p_C.segment<3>(3 * fi);
    const Eigen::MatrixXd& J = params_.law.law == Law::kQuasiStatic ? model.J_S : model.J_D;
    input_.J.middleRows<3>(r) = J.middleRows<3>(3 * mi);
    input_.gamma.segment<3>(r) = model.gamma.segment<3>(3 * mi);
  }
  return true;
}

Feasibility ServoController::StartTask(const TaskSpec& spec, const FeatureMeasurement& features,
                                       const ModelSnapshot& model, double now) {
  spec.Validate();
  task_.Start(spec, now);
  broyden_ready_ = false;
  Feasibility f;
  f.message = "no model with the task's features yet: feasibility not checked";
  f.predicted_residual = -1.0;
  if (model.valid && !model.has_J_S) {
    // A zero J_S predicts that no gripper motion moves the features, which
    // refused every task as unreachable.
    f.message = "the model carries no J_S (fem_server compute_J_S: false): feasibility not checked";
  } else if (model.valid && features.received >= 0.0 && Select(features, model)) {
    // The static sensitivity J_S relates a gripper displacement to the features' displacement.
    Eigen::MatrixXd J_S(input_.J.rows(), 6);
    for (size_t k = 0; k < spec.feature_ids.size(); ++k) {
      J_S.middleRows<3>(static_cast<Eigen::Index>(3 * k)) =
          model.J_S.middleRows<3>(3 * IndexOf(model.ids, spec.feature_ids[k]));
    }
    f = CheckFeasibility(J_S, input_.x_f - spec.targets[0], params_.feasibility);
  }
  if (!f.feasible && params_.refuse_infeasible) task_.Stop("refused: " + f.message);
  return f;
}

void ServoController::StopTask(const std::string& reason) { task_.Stop(reason); }

const ServoCommand& ServoController::Stop(const char* reason) {
  command_.motion = false;
  command_.V_G_C.setZero();
  command_.reason = reason;
  command_.control = nullptr;
  previous_twist_.setZero();
  return command_;
}

const ServoCommand& ServoController::Cycle(double now, double dt, const FeatureMeasurement& features,
                                           const ModelSnapshot& model) {
  if (!task_.active()) return Stop("no active task");
  if (features.received < 0.0) return Stop("no feature points received");
  if (now - features.received > params_.max_feature_age) return Stop("feature points stale");
  if (model.received < 0.0) return Stop("no deformation model received");
  if (now - model.received > params_.max_model_age) return Stop("deformation model stale");
  if (!model.valid) return Stop("deformation model invalid");
  if (params_.require_tracked && !model.tracked) return Stop("deformation model untracked");
  if (params_.law.law == Law::kQuasiStatic && !model.has_J_S) {
    return Stop("the quasi-static law needs J_S: the model carries none (fem_server compute_J_S: false)");
  }
  if (!Select(features, model)) return Stop("a task feature is not measured or not in the model");

  if (params_.law.law == Law::kBroyden) {
    motion_since_features_ += previous_twist_ * dt;  // gripper motion commanded since the last frame
    if (!broyden_ready_) {
      broyden_.Reset(input_.J);  // start from the model's Jacobian, then learn
      broyden_ready_ = true;
      previous_x_f_ = input_.x_f;
      motion_since_features_.setZero();
    } else if (features.seq != last_feature_seq_) {
      broyden_.Update(input_.x_f - previous_x_f_, motion_since_features_);
      previous_x_f_ = input_.x_f;
      motion_since_features_.setZero();
    }
    input_.J = broyden_.J();
  }
  last_feature_seq_ = features.seq;
  input_.x_star = task_.target();
  const ControlOutput& out = law_.Compute(input_);
  task_.Update(now, out.max_feature_error);
  command_.motion = true;
  command_.V_G_C = out.V_G_C;
  command_.reason = "";
  command_.control = &out;
  previous_twist_ = out.V_G_C;
  return command_;
}

}  // namespace femservo::control
