#include "robot_bridge/mode_machine.h"

namespace femservo {
namespace bridge {

const char* StopReasonText(StopReason reason) {
  switch (reason) {
    case StopReason::kNone: return "";
    case StopReason::kStopCommand: return "stop requested by the controller";
    case StopReason::kOperatorStop: return "stop requested by the operator";
    case StopReason::kDisarm: return "disarmed";
    case StopReason::kCommandExpired: return "command timeout: holding at rest, armed, until the next command";
    case StopReason::kHeartbeatLost: return "controller heartbeat lost";
    case StopReason::kControllerRestarted: return "controller restarted while holding: re-arm to go on";
    case StopReason::kNonFiniteCommand: return "non-finite value in a command";
    case StopReason::kBadFrame: return "unknown twist frame in a command";
    case StopReason::kCommandOutOfRange: return "command beyond the Cartesian limits";
    case StopReason::kJointLimit: return "joint limit";
    case StopReason::kWorkspace: return "gripper outside the workspace box";
    case StopReason::kTrackingError: return "measured joints far from the commanded joints";
    case StopReason::kMeasurementInvalid: return "non-finite value in the measured state";
    case StopReason::kLoopStall: return "control loop stalled";
    case StopReason::kBackendError: return "robot backend error";
  }
  return "unknown";
}

bool ModeMachine::Arm(int64_t session) {
  if (session <= 0) return false;
  if (mode_ != Mode::kIdle && mode_ != Mode::kArmed && mode_ != Mode::kFault) return false;
  mode_ = Mode::kArmed;
  reason_ = StopReason::kNone;
  session_ = session;
  return true;
}

bool ModeMachine::StartRunning() {
  const bool resume = holding() && mode_ == Mode::kStopping && after_stop_ == Mode::kArmed;
  if (mode_ != Mode::kArmed && !resume) return false;
  if (reason_ == StopReason::kCommandExpired) reason_ = StopReason::kNone;
  mode_ = Mode::kRunning;
  return true;
}

void ModeMachine::Stop(StopReason reason) {
  if (holding() && reason != StopReason::kCommandExpired) {
    reason_ = reason;  // a stop asked for during a hold: no command resumes it while braking
    return;
  }
  if (mode_ != Mode::kRunning) return;
  mode_ = Mode::kStopping;
  after_stop_ = Mode::kArmed;
  reason_ = reason;
}

void ModeMachine::Disarm() {
  if (mode_ == Mode::kIdle) return;
  if (mode_ == Mode::kStopping && after_stop_ == Mode::kFault) {
    after_stop_ = Mode::kIdle;  // keep the fault reason for the report
    return;
  }
  if (!IsFault(reason_)) reason_ = StopReason::kDisarm;
  session_ = 0;
  mode_ = Mode::kStopping;
  after_stop_ = Mode::kIdle;
}

void ModeMachine::Fault(StopReason reason) {
  if (!IsFault(reason)) return;
  if (mode_ == Mode::kFault) return;
  if (mode_ == Mode::kStopping && after_stop_ == Mode::kFault) return;  // first reason wins
  if (mode_ == Mode::kStopping && after_stop_ == Mode::kIdle && IsFault(reason_)) return;
  reason_ = reason;
  mode_ = Mode::kStopping;
  after_stop_ = Mode::kFault;
}

void ModeMachine::Update(bool at_rest) {
  if (mode_ == Mode::kStopping && at_rest) mode_ = after_stop_;
  if (mode_ == Mode::kIdle) session_ = 0;
}

}  // namespace bridge
}  // namespace femservo
