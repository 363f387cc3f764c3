#include "procs/sim_world/sim_world_node.h"

#include "femservo/heartbeat_t.hpp"
#include "procs/runtime/channels.h"
#include "procs/runtime/config_eigen.h"
#include "procs/translators/truth_translator.h"

namespace femservo {

SimWorldNode::SimWorldNode(const SimWorldConfig& config, ProcessContext& ctx)
    : config_(config), ctx_(ctx), object_(config),
      keep_up_(config.physics_step, config.keep_up_window, config.keep_up_tolerance, ctx.sim_clock != nullptr) {
  spdlog::info("true object: {} ({} nodes, {} tets, E {} Pa), step {} s", config.object.mesh,
               object_.model().num_nodes(), object_.model().num_tets(), config.object.params.young_modulus,
               config.physics_step);
}

void SimWorldNode::Subscribe() {
  ctx_.node.Subscribe<robot_state_t>(channels::kRobotState, [this](const robot_state_t& m, const RxInfo&) {
    std::lock_guard<std::mutex> lock(mutex_);
    X_BG_in_ = PoseFromRowMajor(m.X_BG);
    X_CG_in_ = PoseFromRowMajor(m.X_CG);
    robot_received_ = ctx_.clock.NowSeconds();
  });
  ctx_.node.Subscribe<sim_push_t>(
      channels::kSimPush,
      [this](const sim_push_t& m, const RxInfo&) {
        std::lock_guard<std::mutex> lock(mutex_);
        push_in_ = m;
      },
      [this](const sim_push_t& m) { return CheckPush(m); });
}

ValidationResult SimWorldNode::CheckPush(const sim_push_t& m) const {
  if (m.header.frame != "C") return "frame '" + m.header.frame + "', expected C";
  const Eigen::Vector3d f(m.force_C[0], m.force_C[1], m.force_C[2]);
  if (f.norm() > config_.max_push_force) {
    return "force " + std::to_string(f.norm()) + " N above max_push_force " + std::to_string(config_.max_push_force);
  }
  if (!(m.radius > 0.0 && m.radius <= 0.1)) return "radius " + std::to_string(m.radius) + " m outside (0, 0.1]";
  if (!(m.duration >= 0.0 && m.duration <= 5.0)) return "duration " + std::to_string(m.duration) + " s outside [0, 5]";
  Eigen::Vector3d p;
  if (m.feature_id != 0 && !object_.FeatureB(m.feature_id, &p)) {
    return "no feature " + std::to_string(m.feature_id) + " on the object";
  }
  return std::nullopt;
}

void SimWorldNode::ApplyPush(double now, const Eigen::Isometry3d& X_BC) {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    if (push_in_) {
      push_ = *push_in_;
      push_in_.reset();
      push_end_ = push_.duration > 0.0 ? now + push_.duration : -1.0;
      spdlog::info("push {:.2f} N for {:.2f} s around {}", Eigen::Vector3d(push_.force_C[0], push_.force_C[1],
                                                                          push_.force_C[2]).norm(),
                   push_.duration, push_.feature_id != 0 ? "feature " + std::to_string(push_.feature_id) : "a point");
    }
  }
  if (push_end_ < 0.0) return;
  if (now >= push_end_) {
    object_.ClearPush();
    push_end_ = -1.0;
    return;
  }
  // Around the feature where it is now (it moves with the push), or a fixed point.
  Eigen::Vector3d centre_B;
  if (push_.feature_id == 0 || !object_.FeatureB(push_.feature_id, &centre_B)) {
    centre_B = X_BC * Eigen::Vector3d(push_.point_C[0], push_.point_C[1], push_.point_C[2]);
  }
  const Eigen::Vector3d force_B = X_BC.linear() * Eigen::Vector3d(push_.force_C[0], push_.force_C[1], push_.force_C[2]);
  object_.Push(centre_B, force_B, push_.radius);
}

void SimWorldNode::Tick(double now, double dt, int64_t overruns) {
  if (!started_) {
    started_ = true;
    if (ctx_.sim_clock != nullptr) {
      const double factor = ctx_.sim_clock->time_factor();
      keep_up_detail_ = fmt::format("follows SIM_CLOCK at time factor {:.2f}", factor);
      health_dirty_ = true;
      spdlog::info("{}: a {:.3g} ms physics step has {:.3g} ms of wall time", keep_up_detail_,
                   1e3 * config_.physics_step, 1e3 * config_.physics_step / std::max(1e-9, factor));
    }
  }
  CheckKeepUp(now, overruns);
  Eigen::Isometry3d X_BG, X_CG;
  double received;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    X_BG = X_BG_in_;
    X_CG = X_CG_in_;
    received = robot_received_;
  }
  if (received < 0.0) {
    UpdateHealth(Input::kWaitingForRobot);
    return;
  }
  if (!object_.placed()) {
    object_.Place(X_BG);
    next_truth_ = now;
  }
  const bool robot_fresh = now - received <= config_.robot_state_timeout;
  ApplyPush(now, X_BG * X_CG.inverse());
  UpdateHealth(!robot_fresh ? Input::kStale : push_end_ >= 0.0 ? Input::kPushed : Input::kFresh);
  // The gripper goes where the robot is, over one physics step.
  const double wall0 = MonotonicSeconds();
  const double cpu0 = ThreadCpuSeconds();
  const bool stepped = object_.Step(X_BG);
  keep_up_.AddStep(MonotonicSeconds() - wall0, ThreadCpuSeconds() - cpu0);
  if (!stepped) {
    spdlog::error("true object step failed ({} so far): back to rest at the gripper", object_.failures());
  }
  if (++steps_ % 250 == 0) {
    const fem::FemData& d = object_.data();
    spdlog::debug("step {}: max |v| {:.4f} m/s, node 0 at ({:.4f}, {:.4f}, {:.4f}) in B", steps_,
                  d.v.colwise().norm().maxCoeff(), d.x(0, 0), d.x(1, 0), d.x(2, 0));
  }
  if (now >= next_truth_) {
    next_truth_ += 1.0 / config_.truth_rate;
    if (next_truth_ < now) next_truth_ = now + 1.0 / config_.truth_rate;
    PublishTruth(X_CG * X_BG.inverse());
  }
  (void)dt;
}

void SimWorldNode::CheckKeepUp(double now, int64_t overruns) {
  const double factor = ctx_.sim_clock != nullptr ? ctx_.sim_clock->time_factor() : 1.0;
  const std::optional<KeepUpVerdict> v = keep_up_.Tick(MonotonicSeconds(), now, overruns, factor);
  if (!v) return;
  std::string detail = v->Describe();
  if (!v->keeps_up) {
    int64_t suppressed = 0;
    if (keep_up_log_.Allow(&suppressed)) {
      spdlog::warn("{}{}", detail,
                   suppressed > 0 ? " (" + std::to_string(suppressed) + " such windows not logged)" : "");
    }
  } else if (!keeps_up_) {
    spdlog::info("keeps up again{}{}", detail.empty() ? "" : ": ", detail);
  }
  if (detail != keep_up_detail_ || v->keeps_up != keeps_up_) health_dirty_ = true;
  keep_up_detail_ = std::move(detail);
  keeps_up_ = v->keeps_up;
}

void SimWorldNode::UpdateHealth(Input input) {
  if (input != input_) health_dirty_ = true;
  input_ = input;
  if (!health_dirty_) return;
  health_dirty_ = false;
  std::string detail = input == Input::kWaitingForRobot ? "waiting for ROBOT_STATE"
                       : input == Input::kStale         ? "ROBOT_STATE stale: gripper held still"
                       : input == Input::kPushed        ? "pushed"
                                                        : "";
  if (!keep_up_detail_.empty()) detail += (detail.empty() ? "" : "; ") + keep_up_detail_;
  ctx_.health.SetDetail(detail);
  if (input == Input::kWaitingForRobot) return;
  const bool ok = input != Input::kStale && keeps_up_;
  ctx_.health.state.store(ok ? heartbeat_t::STATE_RUNNING : heartbeat_t::STATE_DEGRADED);
}

void SimWorldNode::PublishTruth(const Eigen::Isometry3d& X_CB) {
  ctx_.node.Publish(channels::kSimObjectTruth,
                    SceneTruthToMessage(object_.Truth(X_CB), ++truth_seq_, ctx_.clock.NowUtime()));
}

}  // namespace femservo
