#include "procs/robot_bridge/bridge_reporter.h"

#include <spdlog/spdlog.h>

namespace femservo {
namespace {

const char* ModeText(bridge::Mode m) {
  switch (m) {
    case bridge::Mode::kIdle: return "idle";
    case bridge::Mode::kArmed: return "armed";
    case bridge::Mode::kRunning: return "running";
    case bridge::Mode::kStopping: return "stopping";
    case bridge::Mode::kFault: return "fault";
  }
  return "?";
}

}  // namespace

void BridgeReporter::SetBaseDetail(const std::string& detail) {
  std::lock_guard<std::mutex> lock(mutex_);
  base_ = detail;
  UpdateDetail(situation_);
}

std::string BridgeReporter::Situation(const bridge::BridgeOutput& out) {
  if (bridge::IsFault(out.reason) && (out.mode == bridge::Mode::kFault || out.mode == bridge::Mode::kStopping)) {
    return std::string("FAULT: ") + out.reason_text + " (femservo arm to clear)";
  }
  if (out.reason == bridge::StopReason::kCommandExpired && out.mode != bridge::Mode::kRunning) {
    return "holding: command timeout, at rest until the next command (" + std::to_string(out.command_holds) +
           " hold(s) since start)";
  }
  return "";
}

void BridgeReporter::UpdateDetail(const std::string& situation) {
  situation_ = situation;
  std::string detail = base_;
  if (!situation.empty()) detail = detail.empty() ? situation : situation + "; " + detail;
  health_.SetDetail(detail);
}

void BridgeReporter::Observe(const bridge::BridgeOutput& out) {
  std::lock_guard<std::mutex> lock(mutex_);
  if (!first_ && out.mode == mode_ && out.reason == reason_) return;
  const bool was_fault = !first_ && bridge::IsFault(reason_);
  const bool was_hold = !first_ && reason_ == bridge::StopReason::kCommandExpired;
  first_ = false;
  mode_ = out.mode;
  reason_ = out.reason;
  if (bridge::IsFault(out.reason) && !was_fault) {
    spdlog::error("FAULT: {} (mode {}, session {}, last command {:.0f} ms before, twist scale {:.2f}); "
                  "the robot is brought to rest and stays there until `femservo arm`",
                  out.reason_text, ModeText(out.mode), out.session, 1e3 * out.cmd_age, out.twist_scale);
  } else if (out.reason == bridge::StopReason::kCommandExpired && !was_hold) {
    int64_t suppressed = 0;
    if (hold_log_.Allow(&suppressed)) {
      spdlog::warn("command timeout ({:.0f} ms since the last command): holding at rest, armed; the next command "
                   "of session {} resumes (hold {} since start{})",
                   1e3 * out.cmd_age, out.session, out.command_holds,
                   suppressed > 0 ? ", " + std::to_string(suppressed) + " more not logged" : std::string());
    }
  } else if (was_fault && !bridge::IsFault(out.reason) && out.mode == bridge::Mode::kArmed) {
    spdlog::info("fault cleared by ARM: armed, session {}", out.session);
  }
  UpdateDetail(Situation(out));
}

}  // namespace femservo
