#include "procs/robot_bridge/bridge_node.h"

#include <cmath>

#include "procs/runtime/channels.h"
#include "procs/runtime/clock.h"
#include "procs/runtime/fixed_rate_loop.h"
#include "procs/runtime/message_auth.h"
#include "procs/runtime/realtime.h"
#include "procs/translators/bridge_translators.h"

namespace femservo {

BridgeNode::BridgeNode(const BridgeProcessConfig& config, ProcessContext& ctx, bridge::RobotBackend& backend,
                       const CommandAuthority& authority)
    : config_(config), ctx_(ctx), backend_(backend), core_(config.core), key_(authority.key),
      simulated_(config.backend == "sim"), arm_authority_(authority.key, config.arm_max_age), reporter_(ctx.health),
      controller_name_(config.controller) {
  if (!key_) reporter_.SetBaseDetail("UNAUTHENTICATED");
}

ValidationResult BridgeNode::ValidateGripperCmd(const gripper_cmd_t& m) const {
  if (m.mac_size != 0 && m.mac_size != 32) return "mac_size " + std::to_string(m.mac_size) + ", expected 0 or 32";
  if (key_) return CheckMessageMac(*key_, m);
  return std::nullopt;  // everything else is the CommandGate's to judge and count
}

void BridgeNode::OnControllerHeartbeat(const heartbeat_t& m, double receipt) {
  // The controller an ARM named is watched once the core took that ARM.
  if (pending_session_ != 0 && armed_session_.load() == pending_session_) {
    controller_name_ = pending_controller_;
    pending_session_ = 0;
  }
  if (m.name != controller_name_ || m.state == heartbeat_t::STATE_STOPPING) return;
  if (m.pid != controller_pid_ || m.host != controller_host_) {
    // A restarted controller counts its seq from the start again (see
    // BridgeCore::OnNewControllerInstance for why this cannot open a replay).
    if (controller_pid_ != 0) spdlog::info("controller '{}' is a new instance (pid {} on {})", m.name, m.pid, m.host);
    controller_pid_ = m.pid;
    controller_host_ = m.host;
    controller_instances_.fetch_add(1);
  }
  controller_heartbeat_.store(receipt);
}

BridgeNode::~BridgeNode() {
  publisher_stop_.RequestStop();
  if (publisher_.joinable()) publisher_.join();
}

void BridgeNode::OnGripperCmd(const gripper_cmd_t& m) {
  TimedCommand t;
  t.receipt = Now();
  t.wall_utime = ctx_.clock.NowUtime();
  t.cmd = GripperCommandFromMessage(m);
  if (!commands_.Push(t)) queue_drops_.fetch_add(1);
}

void BridgeNode::OnBridgeCmd(const bridge_cmd_t& m) {
  Operator op;
  op.command = m.command;
  if (m.command == bridge_cmd_t::ARM) {
    // Wall time, simulated or not: the operator's tool stamps the ARM with it.
    if (std::optional<std::string> why = arm_authority_.Check(m, WallUtime())) {
      ctx_.health.rejected.fetch_add(1);
      {
        std::lock_guard<std::mutex> lock(arm_refusal_mutex_);
        arm_refusal_ = *why;
      }
      int64_t suppressed = 0;
      if (arm_refusal_log_.Allow(&suppressed)) {
        spdlog::warn("ARM refused: {}{}", *why,
                     suppressed > 0 ? " (" + std::to_string(suppressed) + " more refused since the last report)" : "");
      }
      return;
    }
    op.session = WallUtime();  // unique per arming
    pending_controller_ = m.controller.empty() ? controller_name_ : m.controller;
    pending_session_ = op.session;
    spdlog::info("ARM requested (controller '{}'){}{}", pending_controller_, m.reason.empty() ? "" : ": ", m.reason);
  } else {
    spdlog::info("{} requested{}{}", m.command == bridge_cmd_t::DISARM ? "DISARM" : "STOP",
                 m.reason.empty() ? "" : ": ", m.reason);
  }
  if (!operator_.Push(op)) queue_drops_.fetch_add(1);
}

void BridgeNode::Start() {
  ctx_.node.Subscribe<gripper_cmd_t>(
      channels::kGripperCmd, [this](const gripper_cmd_t& m, const RxInfo&) { OnGripperCmd(m); },
      [this](const gripper_cmd_t& m) { return ValidateGripperCmd(m); });
  ctx_.node.Subscribe<bridge_cmd_t>(channels::kBridgeCmd,
                                    [this](const bridge_cmd_t& m, const RxInfo&) { OnBridgeCmd(m); },
                                    [](const bridge_cmd_t& m) -> ValidationResult {
                                      if (m.command < bridge_cmd_t::ARM || m.command > bridge_cmd_t::STOP) {
                                        return "unknown command " + std::to_string(m.command);
                                      }
                                      return std::nullopt;
                                    });
  ctx_.node.Subscribe<heartbeat_t>(channels::kHeartbeat, [this](const heartbeat_t& m, const RxInfo& rx) {
    OnControllerHeartbeat(m, ctx_.clock.is_simulated() ? Now() : rx.recv_mono);
  });
  if (config_.auto_arm) operator_.Push(Operator{bridge_cmd_t::ARM, WallUtime()});
  publisher_ = std::thread([this] { PublishLoop(); });
}

double BridgeNode::Now() const {
  return ctx_.clock.is_simulated() ? ctx_.clock.NowSeconds() : MonotonicSeconds();
}

bridge::CycleCommand BridgeNode::OnCycle(const bridge::JointMeasurement& measured, double period) {
  const double now = Now();
  const double body_start = MonotonicSeconds();
  if (!started_) {
    started_ = true;
  } else {
    period_sum_ += period;
    ++period_count_;
    snapshot_.period_max = std::max(snapshot_.period_max, period);
    if (period > 1.5e-3) ++snapshot_.late_ticks;
    // Whole periods missed, as FixedRateLoop counts them (HEARTBEAT overruns).
    const double nominal = simulated_ ? config_.sim.period : 1e-3;
    if (period >= 2.0 * nominal) tick_stats_.overruns.fetch_add(static_cast<int64_t>(period / nominal) - 1);
  }
  Operator op;
  while (operator_.Pop(&op)) {
    if (op.command == bridge_cmd_t::ARM) {
      if (core_.Arm(op.session, now)) armed_session_.store(op.session);
    }
    else if (op.command == bridge_cmd_t::DISARM) core_.Disarm();
    else core_.Stop();
  }
  // Before this tick's commands: the new instance's first ones follow its HEARTBEAT.
  const int64_t instances = controller_instances_.load();
  if (instances != instances_seen_) {
    instances_seen_ = instances;
    core_.OnNewControllerInstance();
  }
  const double hb = controller_heartbeat_.load();
  if (hb > last_heartbeat_seen_) {
    last_heartbeat_seen_ = hb;
    core_.OnControllerHeartbeat(hb);
  }
  TimedCommand t;
  while (commands_.Pop(&t)) core_.OnCommand(t.cmd, t.receipt, t.wall_utime);
  if (ctx_.stop.stop_requested()) {
    if (stop_requested_at_ < 0.0) {
      stop_requested_at_ = now;
      core_.Disarm();  // ramp to rest within the limits
    }
  }
  const bridge::BridgeOutput& out = core_.Tick(now, measured);
  snapshot_.out = out;
  snapshot_.measured = measured;
  snapshot_.counters = core_.counters();
  snapshot_.period_mean = period_count_ > 0 ? period_sum_ / static_cast<double>(period_count_) : 0.0;
  ++snapshot_.tick;
  snapshots_.Write(snapshot_);

  tick_stats_.ticks.fetch_add(1);
  tick_stats_.window_ticks.fetch_add(1);
  const double body = MonotonicSeconds() - body_start;
  double worst = tick_stats_.worst_body.load();
  while (body > worst && !tick_stats_.worst_body.compare_exchange_weak(worst, body)) {
  }

  bridge::CycleCommand cmd;
  cmd.dq = out.dq_cmd;
  if (stop_requested_at_ >= 0.0) {
    const bool at_rest = out.dq_cmd.cwiseAbs().maxCoeff() == 0.0 && out.mode != bridge::Mode::kStopping;
    if (at_rest) rest_reached_.store(true);
    cmd.finished = at_rest || now - stop_requested_at_ > config_.shutdown_timeout;
  }
  return cmd;
}

void BridgeNode::Fill(const Snapshot& s, robot_state_t* m) const {
  RobotStateToMessage(s.out, s.measured, m);
  m->period_mean = s.period_mean;
  m->period_max = s.period_max;
  m->late_ticks = s.late_ticks;
  m->arm_nonce = arm_authority_.nonce();
  m->simulated = simulated_;
  m->arms_refused = arm_authority_.refused();
}

void BridgeNode::PublishLoop() {
  // Stamped and paced in the process's time: simulated, ROBOT_STATE follows SIM_CLOCK.
  FixedRateLoop loop(ctx_.clock, 1.0 / config_.state_rate, publisher_stop_);
  robot_state_t msg{};
  msg.header.frame = "B";
  Snapshot s;
  int64_t published_dropped = 0;
  loop.Run([&](int64_t now_utime, double) {
    if (!snapshots_.Read(&s)) return;
    msg.header.utime = now_utime;
    msg.header.seq++;
    Fill(s, &msg);
    {
      std::lock_guard<std::mutex> lock(arm_refusal_mutex_);
      msg.arm_refusal = arm_refusal_;
    }
    reporter_.Observe(s.out);
    ctx_.node.Publish(channels::kRobotState, msg);
    // Commands the gate refused count as dropped in HEARTBEAT, with queue overflows.
    const int64_t dropped = s.counters.dropped() + queue_drops_.load();
    if (dropped != published_dropped) {
      ctx_.health.dropped.fetch_add(dropped - published_dropped);
      published_dropped = dropped;
    }
    const bool fault = s.out.mode == bridge::Mode::kFault;
    ctx_.health.state.store(fault ? heartbeat_t::STATE_FAULT : heartbeat_t::STATE_RUNNING);
  });
}

int BridgeNode::Run() {
  // On simulated time the core starts at the first SIM_CLOCK.
  if (!ctx_.clock.WaitUntilStarted(ctx_.stop)) return 0;
  core_.Start(Now(), backend_.ReadOnce());
  if (config_.realtime) {
    const std::string refused = TryRealtime(90, true);
    if (!refused.empty()) {
      spdlog::warn("no real-time scheduling: {}", refused);
      reporter_.SetBaseDetail(std::string(key_ ? "" : "UNAUTHENTICATED; ") + "not real-time: " + refused);
    }
  }
  while (!ctx_.stop.stop_requested()) {
    if (backend_.Run(this)) break;  // finished: a stop brought the robot to rest
    if (ctx_.stop.stop_requested()) break;
    // The robot stopped itself (reflex, libfranka error): latch a fault, keep
    // reporting, and restart the loop only after an explicit re-arm.
    spdlog::error("robot stopped by the backend: {}", backend_.last_error());
    core_.OnBackendError(backend_.ReadOnce());
    while (!ctx_.stop.stop_requested()) {
      OnCycle(backend_.ReadOnce(), 0.01);
      if (core_.mode() == bridge::Mode::kArmed) {
        if (backend_.Recover()) break;
        core_.OnBackendError(backend_.ReadOnce());
      }
      ctx_.stop.SleepFor(0.01);
    }
  }
  publisher_stop_.SleepFor(0.05);  // let the last state go out
  const bool rest = rest_reached_.load() || core_.output().dq_cmd.cwiseAbs().maxCoeff() == 0.0;
  if (!rest) spdlog::error("stopped before reaching rest");
  return rest ? 0 : 1;
}

}  // namespace femservo
