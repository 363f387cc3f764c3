#include "controller/servo_controller.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>

namespace femservo::control {

void ServoParams::Validate() const {
  law.Validate();
  if (!(max_feature_age > 0.0) || !(max_model_age > 0.0)) {
    throw std::invalid_argument("servo: max_feature_age and max_model_age must be > 0 s");
  }
  if (!(broyden_rate > 0.0 && broyden_rate <= 1.0)) throw std::invalid_argument("servo: broyden_rate must be in (0, 1]");
  if (!(max_feature_loss >= 0.0) || !(input_loss_after > 0.0) || !(degraded_after > 0.0) || !(max_step_time >= 0.0)) {
    throw std::invalid_argument(
        "servo: max_feature_loss and max_step_time must be >= 0 s, input_loss_after and degraded_after > 0 s");
  }
  if (!(max_feature_drift > 0.0) || !(max_tracking_residual >= 0.0)) {
    throw std::invalid_argument("servo: max_feature_drift must be > 0 m and max_tracking_residual >= 0 m");
  }
  if (!(workspace.min.array() < workspace.max.array()).all()) {
    throw std::invalid_argument("servo: workspace.max must be above workspace.min on every axis");
  }
}

ServoController::ServoController(const ServoParams& params)
    : params_(params), law_(params.law), broyden_(params.broyden_rate), workspace_(params.workspace) {
  params_.Validate();
}

namespace {
int IndexOf(const std::vector<int>& ids, int id) {
  for (size_t i = 0; i < ids.size(); ++i) {
    if (ids[i] == id) return static_cast<int>(i);
  }
  return -1;
}

std::string Mm(double m) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.1f mm", 1e3 * m);
  return buf;
}

std::string Seconds(double s) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.2f s", s);
  return buf;
}
}  // namespace

bool ServoController::Lasted(bool condition, double now, double after, double* since) {
  if (!condition) {
    *since = -1.0;
    return false;
  }
  if (*since < 0.0) *since = now;
  return now - *since >= after;
}

std::string ServoController::Select(const FeatureMeasurement& features, const ModelSnapshot& model, double now) {
  const std::vector<int>& want = task_.spec().feature_ids;
  const Eigen::Index n = static_cast<Eigen::Index>(3 * want.size());
  input_.x_f.resize(n);
  input_.J.resize(n, 6);
  input_.gamma.resize(n);
  // The note is built in place (its capacity kept from cycle to cycle): no
  // allocation while a feature is stood in for.
  note_.clear();
  for (size_t k = 0; k < want.size(); ++k) {
    const int fi = IndexOf(features.ids, want[k]);
    const int mi = IndexOf(model.ids, want[k]);
    if (mi < 0) return "feature " + std::to_string(want[k]) + " is not in the model";
    const Eigen::Index r = static_cast<Eigen::Index>(3 * k);
    const Eigen::Vector3d node = model.x_f.segment<3>(3 * mi);
    const bool measured = fi >= 0 && features.valid[static_cast<size_t>(fi)];
    if (measured) {
      input_.x_f.segment<3>(r) = features.p_C.segment<3>(3 * fi);
      if (now >= 0.0) hold_.Measured(static_cast<int>(k), now, input_.x_f.segment<3>(r), node);
    } else {
      const std::optional<Eigen::Vector3d> stand_in =
          now >= 0.0 ? hold_.Predict(static_cast<int>(k), node) : std::nullopt;
      if (!stand_in) {
        return "feature " + std::to_string(want[k]) + (fi < 0 ? " is not measured" : " is measured invalid");
      }
      input_.x_f.segment<3>(r) = *stand_in;
      const double lost = hold_.LostFor(static_cast<int>(k), now);
      if (lost > params_.max_feature_loss) {
        return "feature " + std::to_string(want[k]) + " unmeasured for " + Seconds(lost) +
               " (the model may stand in for " + Seconds(params_.max_feature_loss) + ")";
      }
      char buf[48];
      std::snprintf(buf, sizeof buf, "%d (%.2f s)", want[k], lost);
      note_.append(note_.empty() ? "predicted by the model: feature " : ", ").append(buf);
    }
    const Eigen::MatrixXd& J = params_.law.law == Law::kQuasiStatic ? model.J_S : model.J_D;
    input_.J.middleRows<3>(r) = J.middleRows<3>(3 * mi);
    input_.gamma.segment<3>(r) = model.gamma.segment<3>(3 * mi);
  }
  return "";
}

Feasibility ServoController::StartTask(const TaskSpec& spec, const FeatureMeasurement& features,
                                       const ModelSnapshot& model, double now) {
  spec.Validate();
  task_.Start(spec, now);
  broyden_ready_ = false;
  hold_.Reset(static_cast<int>(spec.feature_ids.size()));
  workspace_.Reset();
  features_missing_since_ = model_missing_since_ = unselectable_since_ = -1.0;
  degraded_time_ = 0.0;
  stall_step_ = -1;
  Feasibility f;
  f.message = "no model with the task's features yet: feasibility not checked";
  f.predicted_residual = -1.0;
  // Its features must be seen, each one (a target from a feature never
  // measured is a target from nowhere), and the model aligned.
  const auto [failure, why] = Unready(spec, features, model);
  if (failure != TaskFailure::kNone) {
    f.feasible = false;
    f.message = why;
    task_.Fail(failure, why);
    return f;
  }
  // Each feature's offset from its model node, as the task begins: what the
  // model's drift is measured from.
  const bool selected = model.valid && Select(features, model, now).empty();
  if (model.valid && !model.has_J_S) {
    // A zero J_S predicts that no gripper motion moves the features, which
    // refused every task as unreachable.
    f.message = "the model carries no J_S (fem_server compute_J_S: false): feasibility not checked";
  } else if (selected) {
    // The static sensitivity J_S relates a gripper displacement to the features' displacement.
    Eigen::MatrixXd J_S(input_.J.rows(), 6);
    for (size_t k = 0; k < spec.feature_ids.size(); ++k) {
      J_S.middleRows<3>(static_cast<Eigen::Index>(3 * k)) =
          model.J_S.middleRows<3>(3 * IndexOf(model.ids, spec.feature_ids[k]));
    }
    f = CheckFeasibility(J_S, input_.x_f - spec.targets[0], params_.feasibility);
  }
  if (!f.feasible && params_.refuse_infeasible) task_.Fail(TaskFailure::kInfeasible, f.message);
  return f;
}

void ServoController::StopTask(const std::string& reason) { task_.Stop(reason); }

std::pair<TaskFailure, std::string> ServoController::Unready(const TaskSpec& spec, const FeatureMeasurement& features,
                                                             const ModelSnapshot& model) const {
  for (int id : spec.feature_ids) {
    const int fi = IndexOf(features.ids, id);
    if (features.received < 0.0 || fi < 0 || !features.valid[static_cast<size_t>(fi)]) {
      return {TaskFailure::kNotSeen, "feature " + std::to_string(id) +
                                         (features.received < 0.0 ? " is not measured: no FEATURE_POINTS received"
                                          : fi < 0                ? " is not in FEATURE_POINTS"
                                                                  : " is not measured (invalid)")};
    }
  }
  if (params_.require_model_at_start && (model.received < 0.0 || !model.valid)) {
    return {TaskFailure::kModelNotReady, model.received < 0.0
                                             ? "no DEFORMATION_MODEL received"
                                             : "the model is not valid (not aligned with the object yet?)"};
  }
  return {TaskFailure::kNone, ""};
}

const ServoCommand& ServoController::Stop(const char* reason) {
  command_.motion = false;
  command_.V_G_C.setZero();
  command_.reason = reason;
  command_.control = nullptr;
  previous_twist_.setZero();
  return command_;
}

const ServoCommand& ServoController::Fail(TaskFailure failure, const std::string& detail) {
  task_.Fail(failure, detail);
  return Stop(task_.reason().c_str());
}

const ServoCommand& ServoController::Cycle(double now, double dt, const FeatureMeasurement& features,
                                           const ModelSnapshot& model) {
  if (!task_.active()) return Stop("no active task");
  // Inputs missing or stale stop the motion at once, and end the task when
  // they stay so.
  const char* features_missing = features.received < 0.0                             ? "no feature points received"
                                 : now - features.received > params_.max_feature_age ? "feature points stale"
                                                                                     : nullptr;
  if (Lasted(features_missing != nullptr, now, params_.input_loss_after, &features_missing_since_)) {
    return Fail(TaskFailure::kFeatureLost, std::string(features_missing) + " for " + Seconds(params_.input_loss_after));
  }
  if (features_missing != nullptr) return Stop(features_missing);
  const char* model_missing = model.received < 0.0                           ? "no deformation model received"
                              : now - model.received > params_.max_model_age ? "deformation model stale"
                              : !model.valid                                 ? "deformation model invalid"
                              // Untracked (no cloud), the model runs open loop: stop, as when it is missing.
                              : params_.require_tracked && !model.tracked ? "deformation model untracked"
                                                                          : nullptr;
  if (Lasted(model_missing != nullptr, now, params_.input_loss_after, &model_missing_since_)) {
    return Fail(TaskFailure::kModelNotReady, std::string(model_missing) + " for " + Seconds(params_.input_loss_after));
  }
  if (model_missing != nullptr) return Stop(model_missing);
  if (params_.law.law == Law::kQuasiStatic && !model.has_J_S) {
    return Stop("the quasi-static law needs J_S: the model carries none (fem_server compute_J_S: false)");
  }
  const std::string missing = Select(features, model, now);
  if (missing.empty()) unselectable_since_ = -1.0;
  if (!missing.empty()) {
    if (missing.find("unmeasured for") != std::string::npos) return Fail(TaskFailure::kFeatureLost, missing);
    // A feature the model does not carry (or never measured): stop, and end
    // the task when it stays so.
    if (Lasted(true, now, params_.input_loss_after, &unselectable_since_)) {
      return Fail(TaskFailure::kModelNotReady, missing + " for " + Seconds(params_.input_loss_after));
    }
    return Stop("a task feature is not measured or not in the model");
  }

  // "Tracked" means tracked: fem_server's own flag and residual, and each
  // feature's measurement against the model's node.
  degraded_.clear();  // built in place, as note_
  char buf[128];
  if (params_.max_tracking_residual > 0.0 && model.tracking_residual > params_.max_tracking_residual) {
    std::snprintf(buf, sizeof buf, "cloud residual %.1f mm > %.1f mm", 1e3 * model.tracking_residual,
                  1e3 * params_.max_tracking_residual);
    degraded_.assign(buf);
  }
  for (size_t k = 0; k < task_.spec().feature_ids.size(); ++k) {
    // A moving feature's measurement and its model node describe instants up
    // to max_feature_age apart: the bound grows by what the feature travels
    // in that time (eq. 25's rate with the last command).
    const int mi = IndexOf(model.ids, task_.spec().feature_ids[k]);
    const Eigen::Vector3d rate = model.J_D.middleRows<3>(3 * mi) * previous_twist_ + model.gamma.segment<3>(3 * mi);
    const double bound = params_.max_feature_drift + rate.norm() * params_.max_feature_age;
    const double drift = hold_.Drift(static_cast<int>(k));
    if (drift > bound) {
      std::snprintf(buf, sizeof buf, "feature %d drifted %.1f mm from the model (bound %.1f mm)",
                    task_.spec().feature_ids[k], 1e3 * drift, 1e3 * bound);
      degraded_.assign(buf);
    }
  }
  // Degraded time accumulates and decays at half the rate, so that a model
  // that is degraded every other frame ends the task too.
  degraded_time_ = std::max(0.0, degraded_time_ + (degraded_.empty() ? -0.5 * dt : dt));
  if (degraded_time_ >= params_.degraded_after) {
    return Fail(TaskFailure::kTrackingDegraded, degraded_.empty() ? std::string("on and off") : degraded_);
  }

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
  command_.V_G_C = out.V_G_C;

  // The workspace: never push through a face; held at one with the error
  // not shrinking, the target is unreachable.
  const bool robot_fresh = robot_.received >= 0.0 && now - robot_.received <= params_.max_model_age;
  const double removed =
      robot_fresh ? workspace_.Limit(Eigen::Isometry3d(robot_.R_BC), robot_.p_BG, &command_.V_G_C) : 0.0;
  const bool held = removed > 1e-4;
  if (workspace_.Stuck(now, held, out.max_feature_error)) {
    return Fail(TaskFailure::kUnreachableWorkspace,
                std::string("the gripper is held at the workspace's ") + workspace_.face() + " face and the error (" +
                    Mm(out.max_feature_error) + ") has not shrunk for " + Seconds(params_.workspace.unreachable_after));
  }
  if (held)
    note_.append(note_.empty() ? "" : "; ")
        .append("held at the workspace's ")
        .append(workspace_.face())
        .append(" face");
  if (!degraded_.empty()) {
    // On a model that does not follow the object: half the gain, not a stop
    // (a stop each degraded frame jolts the object and the model further).
    command_.V_G_C *= 0.5;
    note_.append(note_.empty() ? "" : "; ").append("tracking degraded: ").append(degraded_).append(" (half speed)");
  }

  task_.Update(now, out.max_feature_error);
  // A flat error outside the band for a whole window: the law cannot reduce
  // it (the Jacobian's least-squares residual, or something it does not see).
  if (task_.state() != TaskState::kRunning || task_.step() != stall_step_) {
    stall_step_ = task_.step();
    stall_since_ = now;
    stall_error_ = out.max_feature_error;
  } else if (params_.stall_after > 0.0 && now - stall_since_ >= params_.stall_after) {
    if (std::abs(out.max_feature_error - stall_error_) < params_.stall_progress &&
        out.max_feature_error > task_.spec().tolerance) {
      return Fail(TaskFailure::kInfeasible, "the error has stayed at " + Mm(out.max_feature_error) + " for " +
                                                Seconds(params_.stall_after) +
                                                ": the model's Jacobian cannot reduce it further");
    }
    stall_since_ = now;
    stall_error_ = out.max_feature_error;
  }
  if (task_.state() == TaskState::kRunning && task_.spec().timeout == 0.0 && params_.max_step_time > 0.0 &&
      task_.StepTime(now) > params_.max_step_time) {
    return Fail(TaskFailure::kTimeout, "step " + std::to_string(task_.step()) + " not reached within " +
                                           Seconds(params_.max_step_time) + " (max_step_time)");
  }
  command_.motion = true;
  command_.reason = note_.c_str();
  command_.control = &out;
  previous_twist_ = command_.V_G_C;
  return command_;
}

}  // namespace femservo::control
