#pragma once

#include <cstdint>

namespace femservo {
namespace bridge {

/// Bridge modes (values of robot_state_t.MODE_*).
enum class Mode : int8_t { kIdle = 0, kArmed = 1, kRunning = 2, kStopping = 3, kFault = 4 };

/// Why the bridge stopped. Values >= kHeartbeatLost are faults: they latch
/// until an explicit re-arm. The others bring the robot to rest and keep it
/// armed (docs/design/command_timeout.md).
enum class StopReason : int8_t {
  kNone = 0,
  kStopCommand,        // GRIPPER_CMD with stop = true
  kOperatorStop,       // BRIDGE_CMD STOP
  kDisarm,             // BRIDGE_CMD DISARM
  kCommandExpired,     // no valid command within its timeout: hold at rest, armed
  kHeartbeatLost,      // controller HEARTBEAT older than its timeout
  kControllerRestarted,  // a new controller instance while holding after an expiry
  kNonFiniteCommand,   // NaN/Inf in a command of the current session
  kBadFrame,           // unknown twist frame
  kCommandOutOfRange,  // twist beyond the Panda's Cartesian limits
  kJointLimit,         // measured q outside the limits, or the envelope lost
  kWorkspace,          // G outside the workspace box
  kTrackingError,      // measured q too far from the commanded q
  kMeasurementInvalid, // NaN/Inf in the measured state
  kLoopStall,          // a tick period beyond the stall limit
  kBackendError,       // robot reflex / libfranka exception
};

/// Short English text of a reason (robot_state_t.fault); "" for kNone.
const char* StopReasonText(StopReason reason);
inline bool IsFault(StopReason reason) { return reason >= StopReason::kHeartbeatLost; }

/// The bridge's mode machine: a pure state machine (no clock, no I/O).
///
///   idle --Arm--> armed --first motion command--> running
///   running --Stop/stop command--> stopping --at rest--> armed
///   running --Hold (command expired)--> stopping --at rest--> armed;
///     a motion command resumes running from either (holding() until then)
///   any --Disarm--> stopping --at rest--> idle
///   any --Fault(r)--> stopping --at rest--> fault (latched: reason kept)
///   idle | armed | fault --Arm(new session)--> armed (clears the fault)
///
/// The first fault reason is kept while stopping; a later fault does not
/// overwrite it. Disarm of a faulted bridge goes to idle but keeps the
/// reason until the next Arm.
class ModeMachine {
 public:
  Mode mode() const { return mode_; }
  StopReason reason() const { return reason_; }
  int64_t session() const { return session_; }
  bool running() const { return mode_ == Mode::kRunning; }
  /// Stopped by a command expiry and not resumed since (stopping or armed).
  bool holding() const { return reason_ == StopReason::kCommandExpired && mode_ != Mode::kRunning; }

  /// Starts a new session (> 0). Returns false (nothing changes) unless the
  /// mode is idle, armed or fault, or if session <= 0.
  bool Arm(int64_t session);
  /// Armed -> running, or stopping -> running while holding(). Returns
  /// false in any other mode. Clears a hold's reason.
  bool StartRunning();
  /// Running -> stopping (towards armed) for a non-fault reason
  /// (kCommandExpired: a hold, which a motion command may end at once).
  /// During a hold, another reason replaces the hold's: the robot then
  /// reaches rest before any command runs it again.
  void Stop(StopReason reason);
  /// Any -> stopping (towards idle).
  void Disarm();
  /// Any -> stopping (towards fault), latched.
  void Fault(StopReason reason);
  /// Completes a stop once the commanded motion is at rest.
  void Update(bool at_rest);

 private:
  Mode mode_{Mode::kIdle};
  Mode after_stop_{Mode::kIdle};
  StopReason reason_{StopReason::kNone};
  int64_t session_{0};
};

}  // namespace bridge
}  // namespace femservo
