#include "procs/controller/controller_node.h"

#include "femservo/heartbeat_t.hpp"
#include "femservo/robot_state_t.hpp"
#include "procs/runtime/channels.h"
#include "procs/runtime/message_auth.h"
#include "procs/translators/controller_translators.h"

namespace femservo {

ControllerNode::ControllerNode(const ControllerConfig& config, ProcessContext& ctx, const CommandAuthority& authority)
    : config_(config), ctx_(ctx), key_(authority.key), servo_(config.ToServoParams()),
      task_freshness_(config.task_max_age) {
  cmd_.header.frame = "C";
  cmd_.twist_frame = gripper_cmd_t::FRAME_C;
  cmd_.mac_size = 0;
  status_.header.frame = "C";
  status_.law = config.law;
}

void ControllerNode::Subscribe() {
  LcmNode& node = ctx_.node;
  node.Subscribe<feature_points_t>(
      channels::kFeaturePoints,
      [this](const feature_points_t& m, const RxInfo&) {
        std::lock_guard<std::mutex> lock(mutex_);
        FeatureMeasurementFromMessage(m, ctx_.clock.NowSeconds(), &features_in_);
      },
      CheckFeaturePoints);
  node.Subscribe<deformation_model_t>(
      channels::kDeformationModel,
      [this](const deformation_model_t& m, const RxInfo&) {
        std::lock_guard<std::mutex> lock(mutex_);
        ModelSnapshotFromMessage(m, ctx_.clock.NowSeconds(), &model_in_);
      },
      CheckDeformationModel);
  node.Subscribe<task_t>(
      channels::kTask,
      [this](const task_t& m, const RxInfo&) {
        if (std::optional<std::string> why = TaskRefusal(m)) {
          ctx_.health.rejected.fetch_add(1);
          int64_t suppressed = 0;
          if (task_refusal_log_.Allow(&suppressed)) {
            spdlog::warn("TASK {} refused: {}{}", m.task_id, *why,
                         suppressed > 0 ? " (" + std::to_string(suppressed) + " more refused)" : "");
          }
          return;
        }
        std::lock_guard<std::mutex> lock(mutex_);
        task_in_ = m;
      },
      CheckTask);
  node.Subscribe<robot_state_t>(
      channels::kRobotState,
      [this](const robot_state_t& m, const RxInfo&) {
        std::lock_guard<std::mutex> lock(mutex_);
        session_in_ = m.session;
        robot_mode_in_ = m.mode;
        robot_in_ = RobotPoseFromMessage(m, ctx_.clock.NowSeconds());
        if (m.mode == robot_state_t::MODE_FAULT && robot_fault_in_ != m.fault) robot_fault_in_ = m.fault;
      },
      CheckRobotState);
}

std::optional<std::string> ControllerNode::TaskRefusal(const task_t& task) {
  if (!key_) return std::nullopt;
  // Anyone may stop; only the key's holder may start a motion.
  if (task.action == task_t::ACTION_STOP || task.action == task_t::ACTION_PAUSE) return std::nullopt;
  if (std::optional<std::string> bad = CheckMessageMac(*key_, task)) return *bad;
  if (std::optional<std::string> stale = task_freshness_.Check(task.header.utime, WallUtime())) return *stale;
  task_freshness_.Accept(task.header.utime);
  return std::nullopt;
}

void ControllerNode::EndTaskOnBridgeChange() {
  if (!servo_.task().active() || robot_mode_ < 0) return;
  if (robot_mode_ == robot_state_t::MODE_FAULT) {
    servo_.StopTask("robot_bridge fault: " + (robot_fault_.empty() ? std::string("(no reason given)") : robot_fault_));
  } else if (task_session_ == 0 && session_ != 0) {
    task_session_ = session_;  // sent before the ARM: it runs in the session the ARM began
    return;
  } else if (task_session_ != 0 && session_ != task_session_) {
    servo_.StopTask("robot_bridge session " + std::to_string(task_session_) +
                    " ended (disarmed, re-armed or restarted): send the task again");
  } else {
    return;
  }
  spdlog::warn("task {} ended: {}", task_id_, servo_.task().reason());
}

void ControllerNode::HandleTask(const task_t& task, double now) {
  task_id_ = task.task_id;
  switch (task.action) {
    case task_t::ACTION_START: {
      task_session_ = session_;
      // A task sent as the processes start waits (start_wait) for its
      // features and an aligned model rather than being refused at once.
      pending_start_ = task;
      pending_until_ = now + config_.start_wait;
      TryStartPending(now);
      break;
    }
    case task_t::ACTION_STOP:
      pending_start_.reset();
      servo_.StopTask("stopped by TASK");
      break;
    case task_t::ACTION_PAUSE:
      pending_start_.reset();
      servo_.StopTask("paused by TASK");
      break;
    case task_t::ACTION_RESUME: spdlog::warn("resume is not supported: send the task again"); break;
    default: break;
  }
}

void ControllerNode::TryStartPending(double now) {
  if (!pending_start_) return;
  const task_t& task = *pending_start_;
  const control::TaskSpec spec = TaskSpecFromMessage(task);
  if (servo_.Unready(spec, features_, model_).first != control::TaskFailure::kNone && now < pending_until_) return;
  const control::Feasibility f = servo_.StartTask(spec, features_, model_, now);
  predicted_residual_ = f.predicted_residual;
  if (!servo_.task().active()) {
    spdlog::warn("task {} refused: {}", task.task_id, servo_.task().reason());
  } else if (f.warning || !f.feasible) {
    spdlog::warn("task {}: {}", task.task_id, f.message);
  } else {
    spdlog::info("task {} started ({} step(s)): {}", task.task_id, task.n_steps, f.message);
  }
  pending_start_.reset();
}

void ControllerNode::Tick(double now, double dt) {
  std::optional<task_t> task;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    features_ = features_in_;  // same sizes as last time: copies without allocating
    model_ = model_in_;
    session_ = session_in_;
    robot_mode_ = robot_mode_in_;
    servo_.ObserveRobot(robot_in_);
    if (robot_mode_ == robot_state_t::MODE_FAULT && robot_fault_ != robot_fault_in_) robot_fault_ = robot_fault_in_;
    task.swap(task_in_);
  }
  if (task) HandleTask(*task, now);
  TryStartPending(now);
  EndTaskOnBridgeChange();
  const control::ServoCommand& cmd = servo_.Cycle(now, dt, features_, model_);
  Publish(now, cmd);
  const bool degraded = servo_.task().active() && !cmd.motion;
  ctx_.health.state.store(degraded ? heartbeat_t::STATE_DEGRADED : heartbeat_t::STATE_RUNNING);
  if (cmd.reason != stop_reason_) {
    stop_reason_ = cmd.reason;
    std::string detail = stop_reason_;
    if (!key_) detail += detail.empty() ? "UNAUTHENTICATED" : "; UNAUTHENTICATED";
    ctx_.health.SetDetail(detail);
    if (servo_.task().active() && !cmd.motion) spdlog::warn("no motion: {}", stop_reason_);
  }
}

void ControllerNode::Publish(double now, const control::ServoCommand& cmd) {
  const int64_t utime = ctx_.clock.NowUtime();
  cmd_.header.utime = utime;
  cmd_.header.seq++;
  cmd_.source_seq = features_.seq;
  cmd_.source_utime = features_.utime;
  cmd_.model_seq = model_.seq;
  cmd_.session = session_;
  cmd_.stop = !cmd.motion;
  for (int i = 0; i < 3; ++i) {
    cmd_.v[i] = cmd.V_G_C(i);
    cmd_.w[i] = cmd.V_G_C(3 + i);
  }
  cmd_.timeout = config_.command_timeout;
  if (key_) SignMessage(*key_, &cmd_);
  ctx_.node.Publish(channels::kGripperCmd, cmd_);

  const control::TaskSequencer& task = servo_.task();
  status_.header.utime = utime;
  status_.header.seq++;
  status_.task_id = task_id_;
  status_.step = task.step();
  switch (task.state()) {
    case control::TaskState::kIdle: status_.state = control_status_t::STATE_IDLE; break;
    case control::TaskState::kRunning: status_.state = control_status_t::STATE_RUNNING; break;
    case control::TaskState::kConverged: status_.state = control_status_t::STATE_CONVERGED; break;
    case control::TaskState::kDone: status_.state = control_status_t::STATE_DONE; break;
    case control::TaskState::kStopped: status_.state = control_status_t::STATE_STOPPED; break;
  }
  status_.reason = task.state() == control::TaskState::kStopped ? task.reason() : cmd.reason;
  if (cmd.control != nullptr) {
    const control::ControlOutput& out = *cmd.control;
    status_.n3 = static_cast<int32_t>(out.error.size());
    status_.error.assign(out.error.data(), out.error.data() + out.error.size());
    status_.error_norm = out.error_norm;
    status_.max_feature_error = out.max_feature_error;
    status_.condition_number = out.condition_number;
  } else {
    status_.condition_number = 0.0;
  }
  for (int i = 0; i < 6; ++i) status_.V_G_C[i] = cmd.V_G_C(i);
  status_.predicted_residual = predicted_residual_;
  status_.overruns = loop_stats_ != nullptr ? loop_stats_->overruns.load() : 0;
  ctx_.node.Publish(channels::kControlStatus, status_);
  (void)now;
}

}  // namespace femservo
